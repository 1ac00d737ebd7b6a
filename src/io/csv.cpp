#include "io/csv.h"

#include <fmt/format.h>

#include <charconv>
#include <cstring>
#include <stdexcept>

namespace xquad {
namespace {

constexpr size_t kBufferBytes = 1 << 20;
constexpr size_t kMaxRowBytes = 64 * 32;  // 32 columns at most 24 chars each, with room to spare

}  // namespace

const std::vector<std::string>& TimeseriesColumns() {
  static const std::vector<std::string> columns = {"t_s",
                                                   "roll_rad",
                                                   "pitch_rad",
                                                   "yaw_rad",
                                                   "p_radps",
                                                   "q_radps",
                                                   "r_radps",
                                                   "x_m",
                                                   "y_m",
                                                   "z_m",
                                                   "w1_radps",
                                                   "w2_radps",
                                                   "w3_radps",
                                                   "w4_radps",
                                                   "dist_N",
                                                   "u1_cmd_N",
                                                   "tau_x_cmd_Nm",
                                                   "tau_y_cmd_Nm",
                                                   "tau_z_cmd_Nm",
                                                   "tau_dist_x_Nm",
                                                   "tau_dist_y_Nm",
                                                   "tau_dist_z_Nm",
                                                   "saturated",
                                                   "w_afc_roll_radps",
                                                   "w_afc_pitch_radps",
                                                   "tau_est_x_Nm",
                                                   "tau_est_y_Nm"};
  return columns;
}

std::string FormatShortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

CsvWriter::CsvWriter(const std::string& path) : buffer_(kBufferBytes) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
  const std::string header = fmt::format("{}\n", fmt::join(TimeseriesColumns(), ","));
  std::memcpy(buffer_.data(), header.data(), header.size());
  used_ = header.size();
}

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvWriter::Put(double v) {
  const auto r = std::to_chars(buffer_.data() + used_, buffer_.data() + buffer_.size(), v);
  used_ = static_cast<size_t>(r.ptr - buffer_.data());
  buffer_[used_++] = ',';
}

void CsvWriter::Write(const LogRow& row) {
  if (buffer_.size() - used_ < kMaxRowBytes) Flush();
  Put(row.t_s);
  Put(row.attitude.roll_rad);
  Put(row.attitude.pitch_rad);
  Put(row.attitude.yaw_rad);
  for (int i = 0; i < 3; ++i) Put(row.w_WB_B[i]);
  for (int i = 0; i < 3; ++i) Put(row.p_WB_W[i]);
  for (double w : row.w_radps) Put(w);
  Put(row.dist_N);
  Put(row.cmd.u1_N);
  for (int i = 0; i < 3; ++i) Put(row.cmd.tau_B[i]);
  for (int i = 0; i < 3; ++i) Put(row.tau_dist_B[i]);
  buffer_[used_++] = row.saturated ? '1' : '0';
  buffer_[used_++] = ',';
  Put(row.w_afc_radps.x());
  Put(row.w_afc_radps.y());
  Put(row.tau_est_B.x());
  Put(row.tau_est_B.y());
  buffer_[used_ - 1] = '\n';  // the last Put's separator ends the row
}

void CsvWriter::Flush() {
  if (used_ > 0 && std::fwrite(buffer_.data(), 1, used_, file_) != used_) {
    throw std::runtime_error(fmt::format("write error: {}", std::strerror(errno)));
  }
  used_ = 0;
}

void CsvWriter::Close() {
  if (file_ == nullptr) return;
  Flush();
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) throw std::runtime_error(fmt::format("write error on close: {}", std::strerror(errno)));
}

}  // namespace xquad
