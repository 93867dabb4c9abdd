// The running minimum and maximum of every column of a stream of rows
// (each value optional), for the summaries' "min max": the rows need not
// be kept. Shared by `kingpin sweep --summary` and `kingpin vehicle
// --summary`.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace kingpin::host {

class ColumnRanges {
 public:
  explicit ColumnRanges(size_t columns)
      : any_(columns, false), lo_(columns, 0.0), hi_(columns, 0.0) {}

  // `Record`: any indexable sequence of std::optional<double>, `columns` long.
  template <typename Record>
  void add(const Record& r) {
    for (size_t c = 0; c < any_.size(); ++c) {
      if (!r[c]) continue;
      const double v = *r[c];
      lo_[c] = any_[c] && lo_[c] <= v ? lo_[c] : v;
      hi_[c] = any_[c] && hi_[c] >= v ? hi_[c] : v;
      any_[c] = true;
    }
  }

  // Whether column c had a value in any row; its least and greatest.
  bool any(size_t c) const { return any_[c]; }
  double min(size_t c) const { return lo_[c]; }
  double max(size_t c) const { return hi_[c]; }

 private:
  std::vector<bool> any_;
  std::vector<double> lo_;
  std::vector<double> hi_;
};

}  // namespace kingpin::host
