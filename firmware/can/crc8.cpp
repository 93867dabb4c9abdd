#include "can/crc8.hpp"

namespace kingpin::can {

uint8_t crc8_sae_j1850(const uint8_t* bytes, size_t count) {
  uint8_t crc = kCrc8Init;
  for (size_t i = 0; i < count; ++i) crc = crc8_update(crc, bytes[i]);
  return static_cast<uint8_t>(crc ^ kCrc8XorOut);
}

}  // namespace kingpin::can
