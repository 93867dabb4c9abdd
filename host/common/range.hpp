// An optional FROM:TO interval of one input, as the commands take them
// (--travel, --rack, --heave, --roll, ...), in that input's unit.
// A request holds each as std::optional<Range>: absent when not given.
#pragma once

#include <optional>

namespace kingpin::host {

struct Range {
  double from = 0.0;
  double to = 0.0;
};

// A range that moves: given, and FROM != TO.
inline bool swept(const std::optional<Range>& r) { return r && r->from != r->to; }

}  // namespace kingpin::host
