// A classic CAN frame as the core sees it: 11-bit identifier, up to 8 data
// bytes. The HAL converts to and from its bus's own frame type.
#pragma once

#include <stdint.h>

namespace kingpin::can {

struct CanFrame {
  uint32_t id;  // 11-bit standard identifier (flags are the HAL's business)
  uint8_t dlc;  // 0..8 data bytes; anything larger is rejected
  uint8_t data[8];
};

}  // namespace kingpin::can
