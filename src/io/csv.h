#pragma once
// timeseries.csv: one row per logged step, numbers in shortest round-trip form, buffered writes.

#include <cstdio>
#include <string>
#include <vector>

#include "sim/record.h"

namespace xquad {

/// Values of rows a CsvWriter keeps unformatted by default: 64 KiB of doubles (303 rows of the paper runs' 27
/// columns).
constexpr size_t kCsvBlockValues = 8192;

/// Writes LogRows as CSV to a file: the header from the run's columns, then one line per row. The step loop
/// only copies each row's values into a block; the block is formatted in one pass when full (and at Close), so
/// the formatting code and its tables stay in cache from one number to the next instead of being evicted by
/// the step between two rows. No allocation per row. The bytes are the same whatever the block size.
class CsvWriter final : public LogSink {
 public:
  /// Opens `path` for writing; throws EnvironmentError when it cannot. `block_values`: how many values of rows
  /// are kept before they are formatted (at least one row's worth is kept whatever it says).
  explicit CsvWriter(const std::string& path, size_t block_values = kCsvBlockValues);
  ~CsvWriter() override;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Writes the header line.
  void Begin(const std::vector<std::string>& columns) override;
  void Write(const LogRow& row) override;
  /// Formats the rows still in the block, flushes and closes; throws EnvironmentError on a write error.
  void Close();

 private:
  void FormatBlock();
  /// Writes the first `n` bytes of the text and moves the rest to the front.
  void WriteBytes(size_t n);
  /// Writes every whole chunk of the text.
  void WriteChunks();

  std::FILE* file_ = nullptr;
  std::vector<double> block_;  // values of rows not yet formatted, row after row, `block_columns_` per row
  size_t block_used_ = 0;
  int block_columns_ = 0;
  std::vector<char> text_;  // formatted bytes not yet written, from a chunk boundary of the file
  size_t text_used_ = 0;
};

/// Shortest text that reads back as exactly `v` ("nan"/"inf" for non-finite values).
std::string FormatShortest(double v);

}  // namespace xquad
