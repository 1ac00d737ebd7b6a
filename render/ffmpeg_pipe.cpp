#include "render/ffmpeg_pipe.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "config/input_error.h"

extern char** environ;

namespace xquad {

std::string FindFfmpeg() {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/ffmpeg";
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
    start = end + 1;
  }
  return "";
}

FfmpegPipe::FfmpegPipe(const std::string& ffmpeg_path, const std::string& mp4_path, int width, int height, double fps)
    : width_(width), height_(height) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(fmt::format("ffmpeg: pipe: {}", std::strerror(errno)));
  const std::string size = fmt::format("{}x{}", width, height);
  const std::string rate = fmt::format("{}", fps);
  std::vector<std::string> args = {ffmpeg_path, "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                   "-f",        "rawvideo", "-pix_fmt",     "rgb24",     "-s",    size,
                                   "-r",        rate,       "-i",           "-",         "-c:v",  "libx264",
                                   "-pix_fmt",  "yuv420p",  "-f",           "mp4",       mp4_path};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);  // dup2 clears O_CLOEXEC on stdin
  // Its own process group: a Ctrl-C at the terminal reaches only us; we stop at a frame boundary and end it.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg_path.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw EnvironmentError(
        fmt::format("cannot start {} (Debian: apt-get install ffmpeg): {}", ffmpeg_path, std::strerror(rc)));
  }
  pid_ = pid;
  fd_ = fds[1];
}

FfmpegPipe::~FfmpegPipe() {
  if (fd_ >= 0) ::close(fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

void FfmpegPipe::Write(const Image& frame) {
  if (frame.width != width_ || frame.height != height_) {
    throw std::runtime_error(
        fmt::format("ffmpeg: frame is {}x{}, the video {}x{}", frame.width, frame.height, width_, height_));
  }
  // SIGPIPE would kill us if ffmpeg died; ignore it for the write and report EPIPE instead.
  struct sigaction ignore {
  }, old{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old);
  const uint8_t* p = frame.rgb.data();
  size_t left = frame.rgb.size();
  int err = 0;
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      err = errno;
      break;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  ::sigaction(SIGPIPE, &old, nullptr);
  if (err != 0) throw std::runtime_error(fmt::format("ffmpeg stopped taking frames: {}", std::strerror(err)));
}

void FfmpegPipe::Finish() {
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &status, 0);
  } while (r < 0 && errno == EINTR);
  pid_ = -1;
  if (r < 0) throw std::runtime_error(fmt::format("ffmpeg: waitpid: {}", std::strerror(errno)));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFEXITED(status)) throw std::runtime_error(fmt::format("ffmpeg exited with status {}", WEXITSTATUS(status)));
  throw std::runtime_error(fmt::format("ffmpeg was killed by signal {}", WIFSIGNALED(status) ? WTERMSIG(status) : 0));
}

}  // namespace xquad
