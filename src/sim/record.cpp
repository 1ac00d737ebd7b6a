#include "sim/record.h"

#include <algorithm>

#include "config/demand.h"

namespace xquad {

int ColumnIndex(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

int LogLayout::Add(const std::vector<std::string>& names) {
  const int first = static_cast<int>(names_.size());
  for (const std::string& n : names) {
    XQ_DEMAND(ColumnIndex(names_, n) < 0, "two components declared the same log column");
    names_.push_back(n);
  }
  return first;
}

}  // namespace xquad
