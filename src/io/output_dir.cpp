#include "io/output_dir.h"

#include <filesystem>
#include <system_error>

#include <unistd.h>

#include <fmt/format.h>

namespace xquad {

namespace fs = std::filesystem;

OutputDir::OutputDir(const std::string& dir) : dir_(dir) {
  fs::create_directories(dir_);
  staging_ = (fs::path(dir_) / fmt::format(".staging-{}", ::getpid())).string();
  fs::remove_all(staging_);
  fs::create_directory(staging_);
}

OutputDir::~OutputDir() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string OutputDir::Staged(const std::string& file_name) const { return (fs::path(staging_) / file_name).string(); }

void OutputDir::Commit() {
  for (const fs::directory_entry& e : fs::directory_iterator(staging_)) {
    const fs::path target = fs::path(dir_) / e.path().filename();
    if (fs::is_directory(target) && !fs::is_directory(e.path())) fs::remove_all(target);
    if (e.is_directory()) fs::remove_all(target);
    fs::rename(e.path(), target);
  }
  fs::remove_all(staging_);
  committed_ = true;
}

}  // namespace xquad
