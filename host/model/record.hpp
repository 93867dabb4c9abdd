// A row of optional values indexed by a typed column id (Column, or the
// vehicle's VehicleColumn): record[Column::camber_deg]. Code that treats
// every column alike (CSV, ranges, central differences) takes values().
#pragma once

#include <array>
#include <cstddef>
#include <optional>

namespace kingpin::host {

// `Id` has an index_of(Id) found by ADL, below N.
template <typename Id, size_t N>
class Record {
 public:
  using Values = std::array<std::optional<double>, N>;

  // The value of column `id`: empty where it does not exist.
  std::optional<double>& operator[](Id id) { return values_[index_of(id)]; }
  const std::optional<double>& operator[](Id id) const { return values_[index_of(id)]; }

  // Every column's value, in CSV order.
  Values& values() { return values_; }
  const Values& values() const { return values_; }

 private:
  Values values_{};
};

}  // namespace kingpin::host
