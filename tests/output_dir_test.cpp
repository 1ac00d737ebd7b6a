#include "io/output_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/input_error.h"
#include "test_support.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
std::string Read(const fs::path& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

TEST(OutputDir, CommitCreatesTheFolderAndMovesTheFilesIn) {
  const test::TempDir tmp;
  const fs::path dir = tmp / "results";
  {
    OutputDir out(dir.string(), "--out");
    Write(out.Staged("summary.json"), "new");
    EXPECT_FALSE(fs::exists(dir));  // nothing in place before Commit
    out.Commit();
  }
  EXPECT_EQ(Read(dir / "summary.json"), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.parent_path()), fs::directory_iterator()), 1);  // no staging
}

TEST(OutputDir, WithoutCommitNothingIsLeftBehind) {
  const test::TempDir tmp;
  const fs::path dir = tmp / "results";
  {
    OutputDir out(dir.string(), "--out");
    Write(out.Staged("summary.json"), "half-written");
  }
  EXPECT_FALSE(fs::exists(dir));
  EXPECT_TRUE(fs::is_empty(dir.parent_path()));
}

TEST(OutputDir, CommitReplacesItsFilesAndKeepsOthers) {
  const test::TempDir tmp;
  const fs::path dir = tmp / "out";
  fs::create_directories(dir / "validation");
  Write((dir / "summary.json").string(), "old");
  Write((dir / "validation" / "report.md").string(), "kept");
  {
    OutputDir out(dir.string(), "--out");
    Write(out.Staged("summary.json"), "new");
    out.Commit();
  }
  EXPECT_EQ(Read(dir / "summary.json"), "new");
  EXPECT_EQ(Read(dir / "validation" / "report.md"), "kept");
}

TEST(OutputDir, AFileWhereTheFolderShouldBeIsAnInputError) {
  const test::TempDir tmp;
  const fs::path dir = tmp / "out";
  Write(dir.string(), "a file");
  try {
    OutputDir out(dir.string(), "--out");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "error: --out: " + dir.string() + ": exists and is not a folder");  // named by the caller
  }
}

}  // namespace
}  // namespace xquad
