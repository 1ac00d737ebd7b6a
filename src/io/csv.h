#pragma once
// timeseries.csv: one row per logged step, numbers in shortest round-trip form, buffered writes.

#include <cstdio>
#include <string>
#include <vector>

#include "sim/record.h"

namespace xquad {

/// Writes LogRows as CSV to a file: the header from the run's columns, then one line per row. The step loop
/// appends to a preallocated buffer; no allocation per row.
class CsvWriter final : public LogSink {
 public:
  /// Opens `path` for writing; throws std::runtime_error when it cannot.
  explicit CsvWriter(const std::string& path);
  ~CsvWriter() override;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Writes the header line.
  void Begin(const std::vector<std::string>& columns) override;
  void Write(const LogRow& row) override;
  /// Flushes and closes; throws std::runtime_error on a write error.
  void Close();

 private:
  void Put(double v);
  void Flush();

  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  size_t used_ = 0;
};

/// Shortest text that reads back as exactly `v` ("nan"/"inf" for non-finite values).
std::string FormatShortest(double v);

}  // namespace xquad
