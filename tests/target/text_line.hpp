// One line of text built without printf (the bare-metal images have none):
// strings, decimal integers, raw fixed-point values and CAN frames in
// cansend syntax. The line is handed to `emit` when the builder goes out of
// scope.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "can/can_frame.hpp"
#include "fixed/fixed.hpp"

namespace target_text {

class Line {
 public:
  using Emit = void (*)(const char* text);
  explicit Line(Emit emit) : emit_(emit) {}
  Line(const Line&) = delete;
  Line& operator=(const Line&) = delete;
  ~Line() {
    buf_[n_] = '\0';
    emit_(buf_);
  }

  // A fixed-point value as its raw integer: exact, and no formatting to differ.
  Line& operator<<(kingpin::fixed::Fixed v) { return *this << v.raw(); }
  Line& operator<<(const char* s) {
    while (*s != '\0') put(*s++);
    return *this;
  }
  // Any integer type, in decimal.
  template <typename T>
  Line& operator<<(T v) {
    if (v < static_cast<T>(0)) {
      put('-');
      return decimal(uint64_t{0} - static_cast<uint64_t>(v));
    }
    return decimal(static_cast<uint64_t>(v));
  }

  // ID#DATA as cansend takes it: three hex digits, then two per data byte.
  Line& frame(const kingpin::can::CanFrame& f) {
    hex(f.id >> 8 & 0xFu);
    hex(f.id >> 4 & 0xFu);
    hex(f.id & 0xFu);
    put('#');
    for (int i = 0; i < f.dlc && i < 8; ++i) {
      hex(static_cast<unsigned>(f.data[i] >> 4));
      hex(static_cast<unsigned>(f.data[i] & 0xFu));
    }
    return *this;
  }

 private:
  Line& decimal(uint64_t m) {
    char digits[20];
    int k = 0;
    do {
      digits[k++] = static_cast<char>('0' + m % 10);
      m /= 10;
    } while (m != 0);
    while (k > 0) put(digits[--k]);
    return *this;
  }
  void put(char c) {
    if (n_ < sizeof(buf_) - 1) buf_[n_++] = c;
  }
  void hex(unsigned nibble) { put("0123456789ABCDEF"[nibble & 0xFu]); }

  Emit emit_;
  char buf_[256];
  size_t n_ = 0;
};

}  // namespace target_text
