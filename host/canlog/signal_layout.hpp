// Where a DBC signal's bits lie in a payload and how its raw value is read.
// Intel (@1): the LSB at `start`, counting up through the bytes. Motorola
// (@0): the MSB at `start` (bit 7 of a byte is its top), counting down to
// bit 0 and on to the next byte's bit 7. Either way the signal covers the
// bytes first..last; read them as one little-endian (Intel) or big-endian
// (Motorola) number and shift right by `shift`.
#pragma once

#include <cstdint>
#include <optional>

#include "canlog/dbc_file.hpp"

namespace kingpin::host {

struct SignalSpan {
  int first_byte = 0;
  int last_byte = 0;  // inclusive; up to 9 bytes for a 64-bit signal off a byte boundary
  int shift = 0;
};

SignalSpan signal_span(const DbcSignal& s);

// The raw value's 64-bit pattern (sign-extended for a signed signal) from
// `data`, which must hold span.last_byte + 1 bytes.
inline uint64_t read_raw(const SignalSpan& span, int length, bool intel, bool is_signed,
                         const uint8_t* data) {
  __extension__ typedef unsigned __int128 u128;
  u128 acc = 0;
  if (intel) {
    for (int b = span.last_byte; b >= span.first_byte; --b) acc = acc << 8 | data[b];
  } else {
    for (int b = span.first_byte; b <= span.last_byte; ++b) acc = acc << 8 | data[b];
  }
  uint64_t raw = static_cast<uint64_t>(acc >> span.shift);
  if (length < 64) {
    raw &= (uint64_t{1} << length) - 1;
    if (is_signed && ((raw >> (length - 1)) & 1u) != 0) raw |= ~uint64_t{0} << length;
  }
  return raw;
}

// Whether the signal lies within `bytes` bytes.
bool signal_fits(const DbcSignal& s, int bytes);

// The signal's raw value in `data` (`length` bytes) as its 64-bit pattern,
// sign-extended when signed; nullopt when the frame is too short for it.
std::optional<int64_t> signal_raw(const DbcSignal& s, const uint8_t* data, int length);

}  // namespace kingpin::host
