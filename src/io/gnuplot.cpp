#include "io/gnuplot.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

namespace xquad {
namespace {

// POSIX shell single quoting.
std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

bool RunGnuplot(const std::string& dir, const std::string& script_file) {
  static const bool available = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  if (!available) {
    std::fprintf(stderr, "warning: gnuplot not found (Debian: apt-get install gnuplot-nox): %s not drawn\n",
                 script_file.c_str());
    return false;
  }
  const std::string cmd = fmt::format("cd {} && gnuplot {}", ShellQuote(dir), ShellQuote(script_file));
  if (std::system(cmd.c_str()) != 0) {
    std::fprintf(stderr, "warning: gnuplot failed on %s\n", script_file.c_str());
    return false;
  }
  return true;
}

}  // namespace xquad
