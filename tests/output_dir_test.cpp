#include "io/output_dir.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "scenario/input_error.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test process: ctest runs tests of this file in parallel processes.
fs::path Scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("xquad_output_dir_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
std::string Read(const fs::path& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

TEST(OutputDir, CommitCreatesTheFolderAndMovesTheFilesIn) {
  const fs::path dir = Scratch("a") / "results";
  {
    OutputDir out(dir.string());
    Write(out.Staged("summary.json"), "new");
    EXPECT_FALSE(fs::exists(dir));  // nothing in place before Commit
    out.Commit();
  }
  EXPECT_EQ(Read(dir / "summary.json"), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.parent_path()), fs::directory_iterator()), 1);  // no staging
}

TEST(OutputDir, WithoutCommitNothingIsLeftBehind) {
  const fs::path dir = Scratch("b") / "results";
  {
    OutputDir out(dir.string());
    Write(out.Staged("summary.json"), "half-written");
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_TRUE(fs::is_empty(dir.parent_path()));
}

TEST(OutputDir, CommitReplacesItsFilesAndKeepsOthers) {
  const fs::path dir = Scratch("c");
  fs::create_directories(dir / "validation");
  Write((dir / "summary.json").string(), "old");
  Write((dir / "validation" / "report.md").string(), "kept");
  {
    OutputDir out(dir.string());
    Write(out.Staged("summary.json"), "new");
    out.Commit();
  }
  EXPECT_EQ(Read(dir / "summary.json"), "new");
  EXPECT_EQ(Read(dir / "validation" / "report.md"), "kept");
}

TEST(OutputDir, AFileWhereTheFolderShouldBeIsAnInputError) {
  const fs::path dir = Scratch("d");
  Write(dir.string(), "a file");
  EXPECT_THROW(OutputDir(dir.string()), InputError);
}

}  // namespace
}  // namespace xquad
