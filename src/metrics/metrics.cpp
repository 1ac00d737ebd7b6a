#include "metrics/metrics.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "config/input_error.h"

namespace xquad {

SampleStore::SampleStore(size_t block_samples)
    : block_size_(std::max<size_t>(block_samples, 1)), block_(new double[block_size_]) {}

SampleStore::~SampleStore() {
  if (file_ != nullptr) std::fclose(file_);
}

void SampleStore::Spill() {
  if (file_ == nullptr) {
    file_ = std::tmpfile();  // removed by the system when closed, or when the process ends
    if (file_ == nullptr) throw EnvironmentError(std::string("metrics: no temporary file: ") + std::strerror(errno));
    read_.reset(new double[block_size_]);
  }
  if (std::fwrite(block_.get(), sizeof(double), used_, file_) != used_) {
    throw EnvironmentError(std::string("metrics: cannot write the temporary file: ") + std::strerror(errno));
  }
  spilled_ += static_cast<long long>(used_);
  used_ = 0;
}

void SampleStore::ReadBlock(long long first, size_t count, double* out) {
  if (std::fflush(file_) != 0 ||
      std::fseek(file_, static_cast<long>(first * static_cast<long long>(sizeof(double))), SEEK_SET) != 0 ||
      std::fread(out, sizeof(double), count, file_) != count) {
    throw EnvironmentError(std::string("metrics: cannot read the temporary file: ") + std::strerror(errno));
  }
  std::fseek(file_, 0, SEEK_END);
}

AxisMetricsAccumulator::AxisMetricsAccumulator(double dt_s, double band_rad, size_t block_samples)
    : dt_s_(dt_s),
      band_rad_(band_rad),
      // One second of samples and the one at its start; the tail of a shorter run (10%) is shorter still.
      ring_size_(static_cast<size_t>(std::llround(1.0 / dt_s)) + 1),
      ring_(new double[ring_size_]),
      samples_(block_samples) {}

AxisMetrics AxisMetricsAccumulator::Finish() {
  AxisMetrics m;
  if (n_ == 0) return m;
  m.max_abs_error_rad = max_abs_;
  m.rms_error_rad = std::sqrt(sum_sq_ / static_cast<double>(n_));
  m.iae_rad_s = sum_abs_ * dt_s_;
  m.itae_rad_s2 = sum_k_abs_ * dt_s_ * dt_s_;
  // First time after which |e| <= band holds to the end; null if the last sample is outside.
  if (last_outside_band_ == n_ - 1) {
    m.settling_time_s = std::nullopt;
  } else {
    m.settling_time_s = static_cast<double>(last_outside_band_ + 1) * dt_s_;
  }

  // The last second of samples, or the last 10% when the run is shorter than a second; summed oldest first.
  const long long last_index = n_ - 1;
  const double span_s = static_cast<double>(last_index) * dt_s_;
  const long long tail_steps =
      span_s >= 1.0 ? std::llround(1.0 / dt_s_) : std::llround(0.1 * static_cast<double>(last_index));
  const long long first = last_index - std::min(tail_steps, last_index);
  const long long ring = static_cast<long long>(ring_size_);
  double sum = 0.0;
  for (long long k = first; k <= last_index; ++k) sum += ring_[static_cast<size_t>(k % ring)];
  const double e_final = sum / static_cast<double>(last_index - first + 1);
  m.steady_state_error_rad = e_final;

  const double band = 0.02 * m.max_abs_error_rad;
  const long long last_off = samples_.FindLast([&](double e) { return std::abs(e - e_final) > band; });
  if (last_off == last_index) {
    m.settling_to_final_s = std::nullopt;
  } else {
    m.settling_to_final_s = static_cast<double>(last_off + 1) * dt_s_;
  }
  return m;
}

AxisMetrics ComputeAxisMetrics(const std::vector<double>& e, double dt_s, double band_rad) {
  AxisMetricsAccumulator acc(dt_s, band_rad);
  for (double v : e) acc.Add(v);
  return acc.Finish();
}

}  // namespace xquad
