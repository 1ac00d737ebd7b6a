#pragma once
// Exit codes of every command.

#include <atomic>
#include <csignal>

namespace xquad {

/// 0 ok; 1 a check failed (validate); 2 bad input (nothing written); 3 the run diverged; 70 an internal error
/// (a bug; EX_SOFTWARE); 74 the environment (a file that cannot be written, a missing program; EX_IOERR).
enum ExitCode : int {
  kExitOk = 0,
  kExitCheckFailed = 1,
  kExitBadInput = 2,
  kExitDiverged = 3,
  kExitInternal = 70,
  kExitEnvironment = 74
};

/// The exit code of a command stopped by a signal: 128 + the signal's number held in `stop` (SIGINT when
/// none is recorded), so 130 for SIGINT and 143 for SIGTERM.
inline int StoppedExitCode(const std::atomic<int>* stop) {
  const int sig = stop != nullptr ? stop->load() : 0;
  return 128 + (sig != 0 ? sig : SIGINT);
}

}  // namespace xquad
