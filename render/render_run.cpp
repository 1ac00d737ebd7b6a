#include "render/render_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "config/input_error.h"
#include "io/output_dir.h"
#include "io/progress.h"
#include "render/ffmpeg_pipe.h"
#include "render/font_atlas.h"
#include "render/hud.h"
#include "render/png.h"

namespace xquad {

namespace fs = std::filesystem;

namespace {

// The --ghost run: its own errors say they are about --ghost.
RunLog LoadGhost(const std::string& dir) {
  try {
    return LoadRun(dir);
  } catch (const InputError& e) {
    const std::string what = e.what();
    throw InputError("error: --ghost: " + (what.rfind("error: ", 0) == 0 ? what.substr(7) : what));
  }
}

}  // namespace

std::string CheckRenderSetup(const RenderOptions& opt) {
  if (!(opt.fps > 0.0) || !std::isfinite(opt.fps) || opt.fps > 1000.0) {
    throw InputError(fmt::format("error: --fps: {}: must be above 0 and at most 1000", opt.fps));
  }
  const auto check_size = [](const char* name, int v) {
    if (v < 16 || v > 8192 || v % 2 != 0) {
      throw InputError(fmt::format("error: {}: {}: must be even and in 16..8192 (H.264 yuv420p)", name, v));
    }
  };
  check_size("--width", opt.width);
  check_size("--height", opt.height);
  if (opt.png_every < 0) throw InputError(fmt::format("error: --png-every: {}: must be 1 or more", opt.png_every));
  if (opt.hud) {
    const FontAtlas font(FindHudFont(), HudFontPixels(opt.height));  // found, and FreeType reads it
  }
  // Without ffmpeg there is no video: fail before writing anything (no PNG-only half result).
  std::string ffmpeg = FindFfmpeg();
  if (ffmpeg.empty()) {
    throw EnvironmentError(
        "ffmpeg: not found on PATH; `xquad render` pipes frames to it for video.mp4 (Debian: apt-get install ffmpeg)");
  }
  return ffmpeg;
}

bool RenderRun(const RenderOptions& opt, const std::atomic<int>* stop) {
  const std::string ffmpeg = CheckRenderSetup(opt);
  const int png_every = opt.png_every > 0 ? opt.png_every : std::max(1, static_cast<int>(std::lround(opt.fps)));

  // Before the output folder: nothing is left behind when OSMesa fails.
  Renderer renderer(opt.width, opt.height, opt.hud);
  const FrameStyle style{opt.camera, opt.hud};
  // The run is drawn from its staged copy, so that what is swapped in is what was drawn.
  OutputDir out(opt.run_dir, "RUNDIR");
  out.CopyExisting({"video.mp4", "frames"}, "rendering");  // the run as it is, without an earlier rendering
  const RunLog log = [&] {
    try {
      RunLog staged = LoadRun(out.staging_dir());
      staged.csv_path = (fs::path(opt.run_dir) / "timeseries.csv").string();  // messages name RUNDIR
      staged.summary_path = (fs::path(opt.run_dir) / "summary.json").string();
      return staged;
    } catch (const InputError& e) {  // name the run folder, not its staged copy
      std::string m = e.what();
      const size_t at = m.find(out.staging_dir());
      if (at != std::string::npos) m.replace(at, out.staging_dir().size(), opt.run_dir);
      throw InputError(m);
    }
  }();
  std::optional<RunLog> ghost;
  if (!opt.ghost_dir.empty()) {
    ghost = LoadGhost(opt.ghost_dir);
    CheckGhost(log, *ghost);
  }
  const FrameSequence frames(log, ghost ? &*ghost : nullptr, opt.fps);
  if (frames.size() == 0) {
    throw InputError(fmt::format("error: {}: no frame time k/{} inside the logged span",
                                 (fs::path(opt.run_dir) / "timeseries.csv").string(), opt.fps));
  }
  fs::create_directory(out.Staged("frames"));
  FfmpegPipe video(ffmpeg, out.Staged("video.mp4"), opt.width, opt.height, opt.fps);
  Progress progress("render " + opt.run_dir, static_cast<long long>(frames.size()), "frames", true);
  for (size_t k = 0; k < frames.size(); ++k) {
    if (stop != nullptr && stop->load() != 0) {  // ~FfmpegPipe ends ffmpeg, ~OutputDir the staging
      std::fprintf(stderr, "render: stopped after %zu of %zu frames; %s is as it was\n", k, frames.size(),
                   opt.run_dir.c_str());
      return false;
    }
    const Image frame = frames.Draw(&renderer, k, style);
    video.Write(frame);
    if (k % static_cast<size_t>(png_every) == 0) {
      WritePng((fs::path(out.Staged("frames")) / fmt::format("frame_{:05d}.png", k)).string(), frame);
    }
    progress.Done();
  }
  video.Finish();
  out.Commit();
  return true;
}

}  // namespace xquad
