#pragma once
// Pipeline stage 7, record: the log's columns, declared once at set-up by every component (the step loop's
// state, the rotors, each disturbance, the controller), and one row of values per logged step. The CSV header,
// and every sink that looks a column up, read the same list.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/attitude.h"

namespace xquad {

/// One logged physics step: every column's value in `values` (in the order of the names given to
/// LogSink::Begin), and the state again as typed fields for sinks that want them.
struct LogRow {
  double t_s = 0.0;
  Euler attitude;                         ///< true attitude [rad]
  Eigen::Vector3d w_WB_B{0.0, 0.0, 0.0};  ///< true body rates [rad/s]
  Eigen::Vector3d p_WB_W{0.0, 0.0, 0.0};  ///< position [m]
  const double* values = nullptr;         ///< every column, valid during Write only
  int count = 0;
};

/// Receives every logged row, in step order.
class LogSink {
 public:
  virtual ~LogSink() = default;
  /// Called once before the first row with the unit-suffixed column names.
  virtual void Begin(const std::vector<std::string>& /*columns*/) {}
  virtual void Write(const LogRow& row) = 0;
};

/// The index of `name` in `columns`, or -1.
int ColumnIndex(const std::vector<std::string>& columns, const std::string& name);

/// The columns of a run, in order, and the row of values being filled. Each component reserves a block of
/// columns at set-up and writes its values there every step.
class LogLayout {
 public:
  /// Appends columns; returns the index of the first. Names must be new (an invariant: aborts otherwise).
  int Add(const std::vector<std::string>& names);
  const std::vector<std::string>& names() const { return names_; }
  /// The row's values, sized to the columns (call after the last Add).
  double* values() { return values_.data(); }
  void Seal() { values_.assign(names_.size(), 0.0); }

 private:
  std::vector<std::string> names_;
  std::vector<double> values_;
};

}  // namespace xquad
