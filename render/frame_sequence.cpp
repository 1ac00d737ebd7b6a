#include "render/frame_sequence.h"

#include <algorithm>
#include <cmath>

#include "render/hud_text.h"

namespace xquad {

namespace {

constexpr size_t kStripColumns = 800;  // samples kept per line: each column's extremes, so no peak is lost
constexpr size_t kMaxTrailPoints = 1200;

// The smallest "round" number (1, 2 or 5 times a power of ten) at least `x` (> 0).
double RoundScaleUp(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= x * (1.0 - 1e-12)) return m * decade;
  }
  return 10.0 * decade;
}

// The samples of `v` at `t` reduced to each of kStripColumns time columns' smallest and largest, in time order.
void Decimate(const std::vector<double>& t, const std::vector<double>& v, std::vector<double>* t_out,
              std::vector<double>* v_out) {
  const double t0 = t.front(), span = std::max(t.back() - t0, 1e-9);
  const auto column_of = [&](size_t i) {
    return std::min(kStripColumns - 1, static_cast<size_t>((t[i] - t0) / span * kStripColumns));
  };
  for (size_t i = 0; i < t.size();) {
    const size_t column = column_of(i);
    size_t lo = i, hi = i, j = i;
    for (; j < t.size() && column_of(j) == column; ++j) {
      if (v[j] < v[lo]) lo = j;
      if (v[j] > v[hi]) hi = j;
    }
    t_out->push_back(t[std::min(lo, hi)]);
    v_out->push_back(v[std::min(lo, hi)]);
    if (lo != hi) {
      t_out->push_back(t[std::max(lo, hi)]);
      v_out->push_back(v[std::max(lo, hi)]);
    }
    i = j;
  }
}

}  // namespace

std::vector<size_t> FrameRows(const std::vector<double>& t_s, double fps) {
  std::vector<size_t> rows;
  if (t_s.empty() || !(fps > 0.0)) return rows;
  const double t0 = t_s.front(), t1 = t_s.back();
  // Tolerance for a last logged time like 0.9999999999999 that means 1.
  const double eps = 1e-9 * std::max(1.0, std::abs(t1));
  const long k_first = static_cast<long>(std::ceil(t0 * fps - eps * fps));
  const long k_last = static_cast<long>(std::floor((t1 + eps) * fps));
  for (long k = std::max(0L, k_first); k <= k_last; ++k) {
    const double t = static_cast<double>(k) / fps;
    const size_t hi = static_cast<size_t>(std::lower_bound(t_s.begin(), t_s.end(), t) - t_s.begin());
    size_t best = std::min(hi, t_s.size() - 1);
    if (hi > 0 && (hi == t_s.size() || t - t_s[hi - 1] <= t_s[hi] - t)) best = hi - 1;
    rows.push_back(best);
  }
  return rows;
}

FrameSequence::Track FrameSequence::MakeTrack(const RunLog& log, double fps) {
  Track track;
  track.log = &log;
  track.rows = FrameRows(log.t_s, fps);
  Decimate(log.t_s, log.roll_error_rad, &track.roll_t_s, &track.roll_rad);
  Decimate(log.t_s, log.pitch_error_rad, &track.pitch_t_s, &track.pitch_rad);
  return track;
}

FrameSequence::FrameSequence(const RunLog& log, const RunLog* ghost, double fps) : main_(MakeTrack(log, fps)) {
  rows_ = main_.rows;
  if (ghost != nullptr) ghost_ = MakeTrack(*ghost, fps);
  // One error axis for the whole video, round, covering both runs' largest roll and pitch error.
  double max_rad = 0.0;
  for (const Track* t : {&main_, &ghost_}) {
    for (const std::vector<double>* v : {&t->roll_rad, &t->pitch_rad}) {
      for (double e : *v) max_rad = std::max(max_rad, std::abs(e));
    }
  }
  strip_max_rad_ = max_rad > 0.0 ? RoundScaleUp(max_rad) : 0.1;
}

std::vector<Eigen::Vector3d> FrameSequence::Trail(const Track& track, size_t k) const {
  std::vector<Eigen::Vector3d> trail;
  if (track.log == nullptr || track.rows.empty()) return trail;
  k = std::min(k, track.rows.size() - 1);
  const size_t step = track.rows.size() / kMaxTrailPoints + 1;
  for (size_t i = k % step; i <= k; i += step) trail.push_back(track.log->poses[track.rows[i]].p_W);
  return trail;
}

Image FrameSequence::Draw(Renderer* renderer, size_t k, const FrameStyle& style) const {
  const RunLog& log = *main_.log;
  const size_t row = rows_[k];
  const RenderPose& pose = log.poses[row];
  FrameExtras x;
  x.trail_W = Trail(main_, k);
  const RenderPose* ghost_pose = nullptr;
  if (ghost_.log != nullptr && !ghost_.rows.empty()) {
    ghost_pose = &ghost_.log->poses[ghost_.rows[std::min(k, ghost_.rows.size() - 1)]];
    x.ghost_scene = &ghost_.log->scene;
    x.ghost_pose = ghost_pose;
    x.ghost_trail_W = Trail(ghost_, k);
    x.frame_both = true;
  }
  x.hud = style.hud;
  if (!style.hud) return renderer->Render(log.scene, pose, style.camera, x);

  const double t = log.t_s[row];
  HudText text = HudTextOf(log, row, ghost_pose != nullptr ? ghost_.log : nullptr);
  x.text_left = std::move(text.left);
  x.text_right = std::move(text.right);
  x.text_bottom = std::move(text.bottom);

  // The strip: each run's roll and pitch error up to this frame's time.
  const auto upto = [t](const std::vector<double>& ts) {
    return static_cast<size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  };
  for (const Track* track : {&main_, &ghost_}) {
    if (track->log == nullptr) continue;
    const bool ghost = track == &ghost_;
    x.strip.push_back({&track->roll_t_s, &track->roll_rad, upto(track->roll_t_s), 0, ghost});
    x.strip.push_back({&track->pitch_t_s, &track->pitch_rad, upto(track->pitch_t_s), 1, ghost});
  }
  x.strip_t0_s = log.t_s.front();
  x.strip_t1_s = log.t_s.back();
  x.strip_max_rad = strip_max_rad_;
  x.strip_label =
      ghost_pose != nullptr ? "error = reference - state [rad]; dashed: ghost" : "error = reference - state [rad]";
  return renderer->Render(log.scene, pose, style.camera, x);
}

}  // namespace xquad
