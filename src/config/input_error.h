#pragma once
#include <stdexcept>
#include <string>
#include <system_error>

namespace xquad {

/// Bad user input: the message reads `SOURCE: key.path: what is wrong`. main prints it and exits 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// The environment failed us, not the user: a file that cannot be written, a full disk, a missing program
/// (ffmpeg). main prints it and exits 74 (EX_IOERR).
class EnvironmentError : public std::runtime_error {
 public:
  explicit EnvironmentError(const std::string& message) : std::runtime_error(message) {}
};

/// " (why)" when the file system could not look at a path (a name too long, say); "" when it is simply not there.
inline std::string WhyNotThere(const std::error_code& ec) {
  if (!ec || ec == std::errc::no_such_file_or_directory) return "";
  return " (" + ec.message() + ")";
}

}  // namespace xquad
