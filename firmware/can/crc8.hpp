// CRC-8/SAE-J1850: poly 0x1D, init 0xFF, no reflection, xor-out 0xFF
// (check value: "123456789" -> 0x4B). Table-driven, one lookup per byte:
// the receive path runs three 9-byte CRCs per frame, and the bitwise form
// (8 shift-and-xor steps per byte) cost ~600 instructions of it on a
// Cortex-M3. The 256-byte table is constexpr, so it lives in flash.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace kingpin::can {

constexpr uint8_t kCrc8Init = 0xFFu;
constexpr uint8_t kCrc8XorOut = 0xFFu;

// The register after shifting byte `b` through the bitwise CRC from 0:
// entry b of the table.
constexpr uint8_t crc8_table_entry(unsigned b) {
  unsigned crc = b;
  for (int bit = 0; bit < 8; ++bit)
    crc = ((crc & 0x80u) != 0 ? (crc << 1) ^ 0x1Du : crc << 1) & 0xFFu;
  return static_cast<uint8_t>(crc);
}

struct Crc8Table {
  uint8_t entry[256];
};

constexpr Crc8Table make_crc8_table() {
  Crc8Table t = {};
  for (unsigned b = 0; b < 256; ++b) t.entry[b] = crc8_table_entry(b);
  return t;
}

inline constexpr Crc8Table kCrc8Table = make_crc8_table();

// One byte into the CRC register (no init, no xor-out): for CRCs over
// bytes that are not contiguous in memory, such as the E2E ID bytes.
constexpr uint8_t crc8_update(uint8_t crc, uint8_t byte) { return kCrc8Table.entry[crc ^ byte]; }

uint8_t crc8_sae_j1850(const uint8_t* bytes, size_t count);

}  // namespace kingpin::can
