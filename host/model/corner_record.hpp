// One solved pose of a corner as a row of the registry's columns
// (model/characteristic.hpp), each possibly empty (no instant centre of
// parallel lines, no roll centre without a track, columns the tables do
// not hold...). The sweep's rows and the vehicle's per-wheel columns are
// both made of it.
#pragma once

#include "model/characteristic.hpp"
#include "model/record.hpp"

namespace kingpin::host {

using SweepRecord = Record<Column, kColumnCount>;

// Every column of the pose `sample`, from the registry's getters.
SweepRecord corner_record(const CornerSample& sample);

}  // namespace kingpin::host
