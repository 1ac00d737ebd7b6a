// RunGnuplot: gnuplot started in the script's folder, a missing or failing gnuplot a warning (the figure's script
// and data stay), never an error.

#include "io/gnuplot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace xquad {
namespace {

namespace fs = std::filesystem;

// A folder of its own with one script in it, removed on scope exit.
struct ScriptDir {
  explicit ScriptDir(const std::string& name, const std::string& script)
      : path(fs::temp_directory_path() / ("xquad_gnuplot_test_" + std::to_string(::getpid()) + "_" + name)) {
    fs::create_directories(path);
    std::ofstream(path / "s.gp") << script;
  }
  ~ScriptDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  fs::path path;
};

bool GnuplotOnPath() {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "";
  for (size_t start = 0; start <= dirs.size();) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    if (::access((dirs.substr(start, end - start) + "/gnuplot").c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

TEST(Gnuplot, RunsTheScriptInItsFolder) {
  if (!GnuplotOnPath()) GTEST_SKIP() << "no gnuplot on the PATH";
  const ScriptDir dir("ok", "set print 'out.txt'\nprint 42\n");  // a relative name: lands in the working folder
  EXPECT_TRUE(RunGnuplot(dir.path.string(), "s.gp"));
  std::ifstream out(dir.path / "out.txt");
  std::string line;
  EXPECT_TRUE(std::getline(out, line));
  EXPECT_EQ(line, "42");
}

TEST(Gnuplot, AFailingScriptIsAWarning) {
  if (!GnuplotOnPath()) GTEST_SKIP() << "no gnuplot on the PATH";
  const ScriptDir dir("bad", "no_such_command\n");
  testing::internal::CaptureStderr();
  const bool drawn = RunGnuplot(dir.path.string(), "s.gp");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_FALSE(drawn);
  EXPECT_NE(err.find("invalid command"), std::string::npos) << err;  // gnuplot's own message reaches our stderr
  EXPECT_NE(err.find("warning: gnuplot failed on s.gp\n"), std::string::npos) << err;
}

TEST(Gnuplot, MissingFromThePathIsAWarning) {
  const ScriptDir dir("missing", "print 1\n");
  const std::string path = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1);
  testing::internal::CaptureStderr();
  const bool drawn = RunGnuplot(dir.path.string(), "s.gp");
  const std::string err = testing::internal::GetCapturedStderr();
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(drawn);
  EXPECT_EQ(err, "warning: gnuplot not found (Debian: apt-get install gnuplot-nox): s.gp not drawn\n");
}

TEST(Gnuplot, AMissingFolderIsAFailureNotAMissingGnuplot) {
  if (!GnuplotOnPath()) GTEST_SKIP() << "no gnuplot on the PATH";
  testing::internal::CaptureStderr();
  const bool drawn = RunGnuplot("/nonexistent/folder", "s.gp");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_FALSE(drawn);
  EXPECT_EQ(err, "warning: gnuplot failed on s.gp\n");
}

}  // namespace
}  // namespace xquad
