#include "config/data_dir.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "config/input_error.h"

namespace xquad {
namespace {

namespace fs = std::filesystem;

const char* DataDirEnvironment() {
  const char* env = std::getenv("XQUAD_DATA_DIR");
  return env != nullptr && *env != '\0' ? env : nullptr;
}

std::vector<fs::path> Candidates() {
  std::vector<fs::path> c;
  // A folder the user names is the only one looked in: a wrong one is an error, not a fallback.
  if (const char* env = DataDirEnvironment()) return {fs::path(env)};
  const std::string bin = ExecutableFolder();
  if (!bin.empty()) {
    c.push_back(fs::path(bin).parent_path() / "share" / "xquad");
    c.push_back(fs::path(bin) / "share" / "xquad");
  }
  return c;
}

}  // namespace

std::string ExecutableFolder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

const std::string& DataDir() {
  static const std::string dir = [] {
    std::error_code ec;
    for (const fs::path& p : Candidates()) {
      if (fs::is_directory(p / "models", ec)) return p.lexically_normal().string();
    }
    return std::string();
  }();
  return dir;
}

void CheckDataDirEnvironment() {
  const char* env = DataDirEnvironment();
  std::error_code ec;
  if (env != nullptr && !fs::is_directory(fs::path(env) / "models", ec)) {
    throw InputError(
        fmt::format("error: XQUAD_DATA_DIR: {}: no models/ folder there (unset it to use the data "
                    "installed beside the binary)",
                    env));
  }
}

std::string DataDirSearchText() {
  std::string text;
  for (const fs::path& p : Candidates()) text += (text.empty() ? "" : ", ") + p.lexically_normal().string();
  return text.empty() ? "$XQUAD_DATA_DIR (unset)" : text;
}

std::string ResolveDataFile(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (path.empty() || p.is_absolute() || fs::exists(p, ec) || DataDir().empty()) return path;
  const fs::path in_data = fs::path(DataDir()) / p;
  return fs::is_regular_file(in_data, ec) ? in_data.string() : path;
}

}  // namespace xquad
