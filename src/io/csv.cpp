#include "io/csv.h"

#include <fmt/format.h>

#include <charconv>
#include <cstring>
#include <stdexcept>

#include "config/input_error.h"

namespace xquad {
namespace {

// The file is written in chunks of this size, at multiples of it, so the kernel fills whole aligned pages; the
// kernel's cost per byte falls with the chunk (a write loop on ext4 measured ~0.32 ns/byte of system time at 64 KiB,
// ~0.24 at 256 KiB and beyond).
constexpr size_t kChunkBytes = 1 << 18;
constexpr size_t kMaxNumberBytes = 25;  // the longest shortest-round-trip double, "-2.2250738585072014e-308", and ','

}  // namespace

std::string FormatShortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

CsvWriter::CsvWriter(const std::string& path, size_t block_values) : block_(block_values) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw EnvironmentError(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
  // Whole chunks go to write(2) as they are; stdio's buffer would only split them.
  std::setvbuf(file_, nullptr, _IONBF, 0);
}

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvWriter::Begin(const std::vector<std::string>& columns) {
  FormatBlock();
  const std::string header = fmt::format("{}\n", fmt::join(columns, ","));
  if (text_.size() < text_used_ + header.size()) text_.resize(text_used_ + header.size());
  std::memcpy(text_.data() + text_used_, header.data(), header.size());
  text_used_ += header.size();
  WriteChunks();
}

void CsvWriter::Write(const LogRow& row) {
  if (row.count <= 0) return;  // an empty row has no line
  const size_t n = static_cast<size_t>(row.count);
  if (row.count != block_columns_) {
    // Set-up (every row of a run has its columns): room for a row in the block, and for a row past a chunk.
    FormatBlock();
    block_columns_ = row.count;
    if (block_.size() < n) block_.resize(n);
    if (text_.size() < kChunkBytes + kMaxNumberBytes * n) text_.resize(kChunkBytes + kMaxNumberBytes * n);
  } else if (block_.size() - block_used_ < n) {
    FormatBlock();
  }
  std::memcpy(block_.data() + block_used_, row.values, n * sizeof(double));
  block_used_ += n;
}

// Between calls less than a chunk of text is left (text_used_ < kChunkBytes), so a row always fits.
void CsvWriter::FormatBlock() {
  if (block_used_ == 0) return;
  const size_t columns = static_cast<size_t>(block_columns_);
  char* p = text_.data() + text_used_;
  char* const chunk_end = text_.data() + kChunkBytes;
  char* const end = text_.data() + text_.size();
  for (size_t i = 0; i < block_used_; i += columns) {
    for (size_t j = 0; j < columns; ++j) {
      p = std::to_chars(p, end, block_[i + j]).ptr;
      *p++ = ',';
    }
    p[-1] = '\n';  // the last separator ends the row
    if (p >= chunk_end) {
      text_used_ = static_cast<size_t>(p - text_.data());
      WriteChunks();
      p = text_.data() + text_used_;
    }
  }
  text_used_ = static_cast<size_t>(p - text_.data());
  block_used_ = 0;
}

void CsvWriter::WriteBytes(size_t n) {
  if (n > 0 && std::fwrite(text_.data(), 1, n, file_) != n) {
    throw EnvironmentError(fmt::format("write error: {}", std::strerror(errno)));
  }
  if (text_used_ > n) std::memmove(text_.data(), text_.data() + n, text_used_ - n);  // (no text: data() may be null)
  text_used_ -= n;
}

void CsvWriter::WriteChunks() {
  while (text_used_ >= kChunkBytes) WriteBytes(kChunkBytes);
}

void CsvWriter::Close() {
  if (file_ == nullptr) return;
  FormatBlock();
  WriteBytes(text_used_);
  const int rc = std::fclose(file_);
  file_ = nullptr;
  if (rc != 0) throw EnvironmentError(fmt::format("write error on close: {}", std::strerror(errno)));
}

}  // namespace xquad
