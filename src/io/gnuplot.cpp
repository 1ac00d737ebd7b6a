#include "io/gnuplot.h"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

extern char** environ;

namespace xquad {

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string GnuplotPalette() {
  // Okabe & Ito (2008), "Color Universal Design": blue, vermillion, bluish green, reddish purple, orange,
  // sky blue, black.
  const char* const colours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};
  std::string s;
  for (int i = 0; i < 7; ++i) s += fmt::format("set linetype {} lc rgb '{}' lw 2\n", i + 1, colours[i]);
  return s + "set linetype cycle 7\n";
}

bool RunGnuplot(const std::string& dir, const std::string& script_file) {
  // gnuplot found on the PATH and started in `dir` (the script names its data and PNG from there), no shell between;
  // its output goes where ours does.
  std::string program = "gnuplot", script = script_file;
  char* argv[] = {program.data(), script.data(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  pid_t pid = -1;
  const int rc = ::posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  std::error_code ec;
  // ENOENT is also what a missing `dir` gives: that one is gnuplot failing, as `cd DIR && gnuplot` did.
  if (rc == ENOENT && std::filesystem::is_directory(dir, ec)) {
    std::fprintf(stderr, "warning: gnuplot not found (Debian: apt-get install gnuplot-nox): %s not drawn\n",
                 script_file.c_str());
    return false;
  }
  int status = 0;
  bool ok = rc == 0;
  if (ok) {
    pid_t r;
    do {
      r = ::waitpid(pid, &status, 0);
    } while (r < 0 && errno == EINTR);
    ok = r == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  if (!ok) {
    std::fprintf(stderr, "warning: gnuplot failed on %s\n", script_file.c_str());
    return false;
  }
  return true;
}

}  // namespace xquad
