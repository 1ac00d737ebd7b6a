#pragma once
#include <stdexcept>
#include <string>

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

}  // namespace xquad
