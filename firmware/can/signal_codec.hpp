// Little-endian (Intel) bit fields of an 8-byte payload, as the DBC lays
// them out: a signal's start bit is its least significant bit, counted
// from bit 0 of byte 0.
//
// Word-based: the payload is read as one little-endian 64-bit value
// (payload bit k = bit k % 8 of byte k / 8), so a field is a shift and a
// mask instead of a loop over its bits. The payload primitives are
// constexpr inline, so that with a constant start and length (every DBC
// signal, in messages.cpp) the shifts fold to constants.
//
// Fields: 1 <= length <= 32 bits from 0 <= start < 64; bits beyond bit 63
// are not there (a field running past the end is cut at bit 63) and a
// length over 32 counts as 32, as in the bit-by-bit codec this replaced.
// A start outside the payload reads 0 and writes nothing.
#pragma once

#include <stdint.h>

namespace kingpin::can {

// Written out byte by byte (no loop): the compiler merges it into two word
// loads or stores, also at -Os.
constexpr uint32_t load_le32(const uint8_t* b) {
  return uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
}

constexpr uint64_t load_le64(const uint8_t (&data)[8]) {
  return uint64_t{load_le32(data + 4)} << 32 | load_le32(data);
}

constexpr void store_le32(uint8_t* b, uint32_t v) {
  b[0] = static_cast<uint8_t>(v & 0xFFu);
  b[1] = static_cast<uint8_t>((v >> 8) & 0xFFu);
  b[2] = static_cast<uint8_t>((v >> 16) & 0xFFu);
  b[3] = static_cast<uint8_t>(v >> 24);
}

constexpr void store_le64(uint8_t (&data)[8], uint64_t v) {
  store_le32(data, static_cast<uint32_t>(v & 0xFFFFFFFFu));
  store_le32(data + 4, static_cast<uint32_t>(v >> 32));
}

// The bits of a field that exist, shifted down to bit 0.
constexpr uint64_t field_bits(int start, int length) {
  int n = length < 32 ? length : 32;
  if (n > 64 - start) n = 64 - start;  // cut at the end of the payload
  return n <= 0 ? 0 : (uint64_t{1} << n) - 1u;
}

constexpr bool start_in_payload(int start) { return start >= 0 && start < 64; }

constexpr uint32_t extract(uint64_t payload, int start, int length) {
  if (!start_in_payload(start)) return 0;
  return static_cast<uint32_t>((payload >> start) & field_bits(start, length));
}

// `payload` with the field replaced by the low bits of `raw`.
constexpr uint64_t insert(uint64_t payload, int start, int length, uint32_t raw) {
  if (!start_in_payload(start)) return payload;
  const uint64_t mask = field_bits(start, length) << start;
  return (payload & ~mask) | ((uint64_t{raw} << start) & mask);
}

// Sign-extends the low `length` bits (1 <= length < 32); (v ^ sign) - sign
// does it without an implementation-defined shift of a negative value.
constexpr int32_t sign_extend(uint32_t v, int length) {
  const uint32_t sign = uint32_t{1} << (length - 1);
  return static_cast<int32_t>(static_cast<int64_t>(v ^ sign) - static_cast<int64_t>(sign));
}

// The same on a payload in memory, for any start and length (out of line).
uint32_t get_unsigned(const uint8_t (&data)[8], int start, int length);
int32_t get_signed(const uint8_t (&data)[8], int start, int length);  // sign-extended
void put_unsigned(uint8_t (&data)[8], int start, int length, uint32_t raw);
void put_signed(uint8_t (&data)[8], int start, int length, int32_t raw);  // two's complement

}  // namespace kingpin::can
