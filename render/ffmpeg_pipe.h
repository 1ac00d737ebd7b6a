#pragma once
// H.264 video by piping raw RGB frames to the `ffmpeg` command-line tool.

#include <string>

#include "render/image.h"

namespace xquad {

/// The ffmpeg program on PATH, or "" when there is none.
std::string FindFfmpeg();

/// One running ffmpeg encoding rgb24 frames of a fixed size to an MP4 file.
class FfmpegPipe {
 public:
  /// Starts `ffmpeg_path` writing `mp4_path`; throws std::runtime_error when it cannot.
  FfmpegPipe(const std::string& ffmpeg_path, const std::string& mp4_path, int width, int height, double fps);
  /// Kills ffmpeg if Finish was not called (an error or a stop: the partial file is thrown away by the caller).
  ~FfmpegPipe();
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  /// Sends one frame (width x height, rows top-down); throws std::runtime_error when ffmpeg is gone.
  void Write(const Image& frame);
  /// Closes the pipe and waits; throws std::runtime_error unless ffmpeg exited with status 0.
  void Finish();

 private:
  int fd_ = -1;
  int pid_ = -1;
  int width_;
  int height_;
};

}  // namespace xquad
