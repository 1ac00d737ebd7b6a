#pragma once
// Error metrics of a run, per axis, over every physics step including t = 0, computed as the run goes.
// Memory is bounded whatever the run's length: max, RMS and settling_time_s are running values, the last-second
// mean comes from a ring buffer summed in time order, and settling_to_final_s (which needs e_final and max|e|,
// known only at the end) reads the samples back from a spill file once the in-memory block is full.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

namespace xquad {

/// Metrics of one axis's error e = reference - true state [rad]. Empty optionals are JSON null.
struct AxisMetrics {
  double max_abs_error_rad = 0.0;
  double rms_error_rad = 0.0;
  std::optional<double> settling_time_s;         ///< first t after which |e| <= band for the rest of the run
  std::optional<double> settling_to_final_s;     ///< likewise for |e - e_final| <= 2% of max |e|
  std::optional<double> steady_state_error_rad;  ///< signed mean of e over the last second (last 10% if shorter)
  double iae_rad_s = 0.0;                        ///< integral of |e| dt, rectangle rule over the samples [rad s]
  double itae_rad_s2 = 0.0;                      ///< integral of t·|e| dt, likewise, t = k dt [rad s²]
};

/// Samples a SampleStore keeps in memory by default (512 KiB of doubles).
inline constexpr long long kDefaultSampleBlock = 1 << 16;

/// Every sample of a run, in order: in memory up to a fixed block, then also in an anonymous temporary file.
class SampleStore {
 public:
  /// `block_samples`: how many samples stay in memory before the store spills to disk.
  explicit SampleStore(size_t block_samples = kDefaultSampleBlock);
  ~SampleStore();
  SampleStore(const SampleStore&) = delete;
  SampleStore& operator=(const SampleStore&) = delete;

  void Append(double v);
  long long size() const { return spilled_ + static_cast<long long>(used_); }
  /// Index of the last sample for which `pred` holds, or -1; reads from the end, stops at the first hit.
  template <class Pred>
  long long FindLast(Pred&& pred);

 private:
  void Spill();
  void ReadBlock(long long first, size_t count, double* out);

  // Not zero-filled: only block_[0, used_) is ever read, and a run writes each sample before that.
  size_t block_size_;
  std::unique_ptr<double[]> block_;
  size_t used_ = 0;
  long long spilled_ = 0;  // samples already in file_
  std::FILE* file_ = nullptr;
  std::unique_ptr<double[]> read_;  // a block read back from file_
};

/// The metrics of one axis, fed one error sample per physics step.
class AxisMetricsAccumulator {
 public:
  /// `dt_s`: time between samples; `band_rad`: the settling band of settling_time_s.
  AxisMetricsAccumulator(double dt_s, double band_rad, size_t block_samples = kDefaultSampleBlock);
  void Add(double e_rad);
  /// The metrics of the samples added so far.
  AxisMetrics Finish();

 private:
  double dt_s_;
  double band_rad_;
  long long n_ = 0;
  double max_abs_ = 0.0;
  double sum_sq_ = 0.0;
  double sum_abs_ = 0.0;              // Σ |e|
  double sum_k_abs_ = 0.0;            // Σ k·|e|
  long long last_outside_band_ = -1;  // index of the last |e| > band
  size_t ring_size_;                  // the last second of samples and one (at least)
  // The ring, oldest overwritten; not zeroed: only written entries are read, and a short run (a one-step case of a
  // sweep) writes a few of its thousand.
  std::unique_ptr<double[]> ring_;
  size_t ring_next_ = 0;  // where sample n_ goes: n_ % ring_size_
  SampleStore samples_;
};

/// Metrics of the error samples e[k] at t = k dt_s (the same numbers as an accumulator fed them in order).
AxisMetrics ComputeAxisMetrics(const std::vector<double>& e_rad, double dt_s, double band_rad);

// Inline: three calls every physics step.
inline void SampleStore::Append(double v) {
  if (used_ == block_size_) Spill();
  block_[used_++] = v;
}

inline void AxisMetricsAccumulator::Add(double e) {
  max_abs_ = std::max(max_abs_, std::abs(e));
  sum_sq_ += e * e;
  sum_abs_ += std::abs(e);
  sum_k_abs_ += static_cast<double>(n_) * std::abs(e);
  if (std::abs(e) > band_rad_) last_outside_band_ = n_;
  ring_[ring_next_] = e;  // ring_[k % size] holds sample k; a wrapping index, not a division per sample
  if (++ring_next_ == ring_size_) ring_next_ = 0;
  samples_.Append(e);
  ++n_;
}

template <class Pred>
long long SampleStore::FindLast(Pred&& pred) {
  for (size_t i = used_; i-- > 0;) {
    if (pred(block_[i])) return spilled_ + static_cast<long long>(i);
  }
  for (long long end = spilled_; end > 0;) {
    const size_t count = static_cast<size_t>(std::min<long long>(end, static_cast<long long>(block_size_)));
    const long long first = end - static_cast<long long>(count);
    ReadBlock(first, count, read_.get());
    for (size_t i = count; i-- > 0;) {
      if (pred(read_[i])) return first + static_cast<long long>(i);
    }
    end = first;
  }
  return -1;
}

}  // namespace xquad
