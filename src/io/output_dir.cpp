#include "io/output_dir.h"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "config/input_error.h"

namespace xquad {

namespace fs = std::filesystem;

OutputDir::OutputDir(const std::string& dir, const std::string& named_by) : dir_(dir), named_by_(named_by) {
  // The staging folder sits beside the result folder (same file system, so Commit can rename), and the
  // result folder itself is made only by Commit: a run that fails leaves no new folder behind.
  const fs::path target = fs::path(dir_).lexically_normal();
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string leaf = target.filename().empty() ? std::string("out") : target.filename().string();
  staging_ = (parent / fmt::format(".{}.staging-{}", leaf, ::getpid())).string();
  std::error_code ec;
  if (fs::exists(target, ec) && !fs::is_directory(target, ec)) {
    throw InputError(fmt::format("error: {}: {}: exists and is not a folder", named_by_, dir_));
  }
  fs::create_directories(parent, ec);
  if (!ec) {
    fs::remove_all(staging_, ec);
    fs::create_directory(staging_, ec);
  }
  if (ec) throw EnvironmentError(fmt::format("{}: {}: cannot write there: {}", named_by_, dir_, ec.message()));
}

OutputDir::~OutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string OutputDir::Staged(const std::string& file_name) const { return (fs::path(staging_) / file_name).string(); }

void OutputDir::Commit() {
  try {
    fs::create_directories(dir_);
    for (const fs::directory_entry& e : fs::directory_iterator(staging_)) {
      const fs::path target = fs::path(dir_) / e.path().filename();
      if (fs::is_directory(target)) fs::remove_all(target);
      fs::rename(e.path(), target);
    }
    fs::remove_all(staging_);
  } catch (const fs::filesystem_error& e) {
    throw EnvironmentError(fmt::format("{}: {}: cannot move the results into place: {}", named_by_, dir_, e.what()));
  }
  committed_ = true;
}

}  // namespace xquad
