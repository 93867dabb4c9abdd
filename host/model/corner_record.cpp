#include "model/corner_record.hpp"

namespace kingpin::host {

SweepRecord corner_record(const CornerSample& sample) {
  SweepRecord r;
  for (const ColumnInfo& c : kColumns) r[c.id] = c.get(sample);
  return r;
}

}  // namespace kingpin::host
