// CRC-8/SAE-J1850 and the E2E protection of a frame, against the catalogued
// check value, AUTOSAR's published CRC-8 examples, a frame worked by hand
// and an independent long-division reference written here.
#include <stddef.h>
#include <stdint.h>

#include <string>

#include "can/crc8.hpp"
#include "can/e2e.hpp"
#include "support/fake_bus.hpp"
#include "support/fixed_helpers.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::can::CanFrame;
using kingpin::can::crc8_sae_j1850;

namespace {

// CRC as polynomial long division: the message (first byte xored with the
// init value 0xFF) times x^8, modulo x^8 + x^4 + x^3 + x^2 + 1, xor 0xFF.
// Works on one bit at a time over the whole message, not a shift register.
uint8_t long_division_crc(const uint8_t* bytes, size_t n) {
  // Bits of M(x) x^8, most significant first.
  std::string bits;
  for (size_t i = 0; i < n; ++i) {
    const unsigned b = i == 0 ? bytes[i] ^ 0xFFu : bytes[i];
    for (int k = 7; k >= 0; --k) bits += ((b >> k) & 1u) != 0 ? '1' : '0';
  }
  bits += "00000000";
  const char* poly = "100011101";  // 0x11D
  for (size_t i = 0; i + 8 < bits.size(); ++i) {
    if (bits[i] != '1') continue;
    for (size_t k = 0; k < 9; ++k) bits[i + k] = bits[i + k] == poly[k] ? '0' : '1';
  }
  unsigned r = 0;
  for (size_t i = bits.size() - 8; i < bits.size(); ++i) r = (r << 1) | (bits[i] == '1' ? 1u : 0u);
  return static_cast<uint8_t>(r ^ 0xFFu);
}

// The bit-by-bit shift register the table-driven CRC replaced: 8 steps of
// shift and conditional xor per byte.
uint8_t bitwise_crc(const uint8_t* bytes, size_t n) {
  unsigned crc = 0xFFu;
  for (size_t i = 0; i < n; ++i) {
    crc ^= bytes[i];
    for (int bit = 0; bit < 8; ++bit)
      crc = ((crc & 0x80u) != 0 ? (crc << 1) ^ 0x1Du : crc << 1) & 0xFFu;
  }
  return static_cast<uint8_t>(crc ^ 0xFFu);
}

CanFrame frame(uint32_t id, const uint8_t (&d)[8]) {
  CanFrame f = {id, 8, {d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]}};
  return f;
}

}  // namespace

TEST_GROUP(CanCrc){};

TEST(CanCrc, CatalogueCheckValue) {
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  LONGS_EQUAL(0x4B, crc8_sae_j1850(text, sizeof text));
  LONGS_EQUAL(0x4B, long_division_crc(text, sizeof text));
}

TEST(CanCrc, EmptyInputIsInitXorOut) {
  // No bytes: the register stays at init 0xFF, then xor-out gives 0x00.
  LONGS_EQUAL(0x00, crc8_sae_j1850(nullptr, 0));
}

// The CRC-8 SAE-J1850 examples of AUTOSAR's CRC library specification.
TEST(CanCrc, AutosarExamples) {
  struct Case {
    uint8_t bytes[9];
    size_t n;
    uint8_t crc;
  };
  const Case cases[] = {
      {{0x00, 0x00, 0x00, 0x00}, 4, 0x59},
      {{0xF2, 0x01, 0x83}, 3, 0x37},
      {{0x0F, 0xAA, 0x00, 0x55}, 4, 0x79},
      {{0x00, 0xFF, 0x55, 0x11}, 4, 0xB8},
      {{0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}, 9, 0xCB},
      {{0x92, 0x6B, 0x55}, 3, 0x8C},
      {{0xFF, 0xFF, 0xFF, 0xFF}, 4, 0x74},
  };
  for (const Case& c : cases) {
    LONGS_EQUAL(c.crc, crc8_sae_j1850(c.bytes, c.n));
    LONGS_EQUAL(c.crc, long_division_crc(c.bytes, c.n));
  }
}

// Residue: the CRC of a message followed by its own CRC is a constant
// (register 0xC4 for this CRC, 0xC4 ^ 0xFF = 0x3B after xor-out).
TEST(CanCrc, Residue) {
  fixed_helpers::Rng rng(0xC4);
  for (int n = 0; n < 200; ++n) {
    uint8_t b[10];
    const size_t len = 1 + static_cast<size_t>(rng.next() % 9u);
    for (size_t i = 0; i < len; ++i) b[i] = static_cast<uint8_t>(rng.next());
    b[len] = crc8_sae_j1850(b, len);
    LONGS_EQUAL(0x3B, crc8_sae_j1850(b, len + 1));
  }
}

TEST(CanCrc, MatchesIndependentReferences) {
  fixed_helpers::Rng rng(17);
  for (int n = 0; n < fixed_helpers::samples(5000, 500); ++n) {
    uint8_t b[16];
    const size_t len = static_cast<size_t>(rng.next() % 17u);
    for (size_t i = 0; i < len; ++i) b[i] = static_cast<uint8_t>(rng.next());
    const uint8_t got = crc8_sae_j1850(b, len);
    LONGS_EQUAL(fake_bus::ref_crc8(b, len), got);
    if (len > 0) LONGS_EQUAL(long_division_crc(b, len), got);
  }
}

// Every one- and two-byte message (each table entry, after each possible
// register value) against the bit-by-bit register, and the one-byte ones
// against long division too.
TEST(CanCrc, TableMatchesBitwiseOnEveryOneAndTwoByteMessage) {
  for (unsigned a = 0; a < 256; ++a) {
    const uint8_t one[1] = {static_cast<uint8_t>(a)};
    LONGS_EQUAL(bitwise_crc(one, 1), crc8_sae_j1850(one, 1));
    LONGS_EQUAL(long_division_crc(one, 1), crc8_sae_j1850(one, 1));
    for (unsigned b = 0; b < 256; ++b) {
      const uint8_t two[2] = {static_cast<uint8_t>(a), static_cast<uint8_t>(b)};
      if (bitwise_crc(two, 2) != crc8_sae_j1850(two, 2))
        FAIL(("two bytes " + std::to_string(a) + " " + std::to_string(b)).c_str());
    }
  }
}

// Frame-sized inputs (the E2E CRC covers 9 bytes) against the bit-by-bit
// register, and e2e_crc against it over the ID bytes and payload 0..6.
TEST(CanCrc, NineByteInputsMatchBitwise) {
  fixed_helpers::Rng rng(1850);
  for (int n = 0; n < fixed_helpers::samples(20000, 2000); ++n) {
    uint8_t b[9];
    for (uint8_t& x : b) x = static_cast<uint8_t>(rng.next());
    LONGS_EQUAL(bitwise_crc(b, 9), crc8_sae_j1850(b, 9));
    const uint32_t id = static_cast<uint32_t>(b[0]) | (static_cast<uint32_t>(b[1] & 0x07u) << 8);
    const uint8_t data[8] = {b[2], b[3], b[4], b[5],
                             b[6], b[7], b[8], static_cast<uint8_t>(rng.next())};
    const uint8_t nine[9] = {static_cast<uint8_t>(id & 0xFFu),
                             static_cast<uint8_t>(id >> 8),
                             b[2],
                             b[3],
                             b[4],
                             b[5],
                             b[6],
                             b[7],
                             b[8]};
    LONGS_EQUAL(bitwise_crc(nine, 9), kingpin::can::e2e_crc(id, data));
  }
}

TEST_GROUP(CanE2e){};

// RideHeight_FL (0x120), Travel 12.34 mm (raw 1234 = 0x04D2), status OK,
// counter 5. CRC over 20 01 | D2 04 00 00 00 00 05 worked by long division
// (and in Python): 0x0F. With the ID big-endian (01 20 ...) it would be 0x26.
TEST(CanE2e, HandWorkedFrame) {
  const uint8_t data[8] = {0xD2, 0x04, 0x00, 0x00, 0x00, 0x00, 0x05, 0x00};
  LONGS_EQUAL(0x0F, kingpin::can::e2e_crc(0x120, data));
  const uint8_t nine[9] = {0x20, 0x01, 0xD2, 0x04, 0x00, 0x00, 0x00, 0x00, 0x05};
  LONGS_EQUAL(0x0F, long_division_crc(nine, sizeof nine));
  const uint8_t big_endian[9] = {0x01, 0x20, 0xD2, 0x04, 0x00, 0x00, 0x00, 0x00, 0x05};
  LONGS_EQUAL(0x26, long_division_crc(big_endian, sizeof big_endian));

  CanFrame f = frame(0x120, data);
  f.data[6] = 0;
  kingpin::can::e2e_protect(f, 5);
  const uint8_t expected[8] = {0xD2, 0x04, 0x00, 0x00, 0x00, 0x00, 0x05, 0x0F};
  MEMCMP_EQUAL(expected, f.data, 8);
  LONGS_EQUAL(0x120, f.id);
  LONGS_EQUAL(8, f.dlc);
  CHECK(kingpin::can::e2e_crc_ok(f));
  LONGS_EQUAL(5, kingpin::can::e2e_counter(f));
}

// AUTOSAR's 9-byte example read as a frame: ID 0x2233 gives the bytes
// 33 22 (low byte first), then 55 AA BB CC DD EE FF as payload 0..6.
TEST(CanE2e, IdIsTwoLittleEndianBytes) {
  const uint8_t data[8] = {0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF, 0x99};
  LONGS_EQUAL(0xCB, kingpin::can::e2e_crc(0x2233, data));
}

TEST(CanE2e, CoversIdAndBytes0To6NotByte7) {
  fixed_helpers::Rng rng(5);
  for (int n = 0; n < 500; ++n) {
    uint8_t data[8];
    for (uint8_t& b : data) b = static_cast<uint8_t>(rng.next());
    const uint32_t id = static_cast<uint32_t>(rng.next() & 0x7FFu);
    const uint8_t crc = kingpin::can::e2e_crc(id, data);
    LONGS_EQUAL(fake_bus::ref_e2e_crc(id, data), crc);
    // A different ID (any single bit of it) changes the CRC.
    for (int bit = 0; bit < 11; ++bit) CHECK(kingpin::can::e2e_crc(id ^ (1u << bit), data) != crc);
    // So does any single payload bit of bytes 0..6 ...
    for (int bit = 0; bit < 56; ++bit) {
      uint8_t d2[8];
      for (int i = 0; i < 8; ++i) d2[i] = data[i];
      d2[bit / 8] = static_cast<uint8_t>(d2[bit / 8] ^ (1u << (bit % 8)));
      CHECK(kingpin::can::e2e_crc(id, d2) != crc);
    }
    // ... and byte 7 (where the CRC goes) is not covered.
    uint8_t d3[8];
    for (int i = 0; i < 8; ++i) d3[i] = data[i];
    d3[7] = static_cast<uint8_t>(~d3[7]);
    LONGS_EQUAL(crc, kingpin::can::e2e_crc(id, d3));
  }
}

TEST(CanE2e, RideHeightIdsHaveDistinctCrcs) {
  // The same payload under RideHeight_FL and _FR must not pass as the other.
  const uint8_t data[8] = {0xD2, 0x04, 0x00, 0x00, 0x00, 0x00, 0x05, 0x00};
  CanFrame f = frame(0x120, data);
  kingpin::can::e2e_protect(f, 5);
  CHECK(kingpin::can::e2e_crc_ok(f));
  f.id = 0x121;
  CHECK_FALSE(kingpin::can::e2e_crc_ok(f));
}

TEST(CanE2e, ProtectWritesCounterThenCrcAndNothingElse) {
  fixed_helpers::Rng rng(99);
  for (int n = 0; n < 500; ++n) {
    uint8_t data[8];
    for (uint8_t& b : data) b = static_cast<uint8_t>(rng.next());
    CanFrame f = frame(static_cast<uint32_t>(rng.next() & 0x7FFu), data);
    const uint8_t counter = static_cast<uint8_t>(rng.next() & 0x0Fu);
    kingpin::can::e2e_protect(f, counter);
    // Bytes 0..5 and bits 52..55 untouched; counter in 48..51; CRC in byte 7.
    MEMCMP_EQUAL(data, f.data, 6);
    LONGS_EQUAL(data[6] & 0xF0u, f.data[6] & 0xF0u);
    LONGS_EQUAL(counter, f.data[6] & 0x0Fu);
    LONGS_EQUAL(fake_bus::ref_e2e_crc(f.id, f.data), f.data[7]);
    CHECK(kingpin::can::e2e_crc_ok(f));
    CHECK(fake_bus::ref_e2e_ok(f));
    LONGS_EQUAL(counter, kingpin::can::e2e_counter(f));
  }
}

TEST(CanE2e, ProtectMasksCounterToFourBits) {
  const uint8_t data[8] = {1, 2, 3, 4, 5, 6, 0xA0, 0};
  CanFrame f = frame(0x220, data);
  kingpin::can::e2e_protect(f, 0x13);
  LONGS_EQUAL(0xA3, f.data[6]);
  CHECK(fake_bus::ref_e2e_ok(f));
}

TEST(CanE2e, EverySingleBitErrorIsDetected) {
  const uint8_t data[8] = {0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0x0E, 0};
  CanFrame f = frame(0x130, data);
  kingpin::can::e2e_protect(f, 0xE);
  CHECK(kingpin::can::e2e_crc_ok(f));
  for (int bit = 0; bit < 64; ++bit) {
    CanFrame g = f;
    g.data[bit / 8] = static_cast<uint8_t>(g.data[bit / 8] ^ (1u << (bit % 8)));
    CHECK_FALSE(kingpin::can::e2e_crc_ok(g));
  }
  for (int bit = 0; bit < 11; ++bit) {
    CanFrame g = f;
    g.id ^= 1u << bit;
    CHECK_FALSE(kingpin::can::e2e_crc_ok(g));
  }
}
