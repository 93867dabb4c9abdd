#include "can/signal_codec.hpp"

namespace kingpin::can {

uint32_t get_unsigned(const uint8_t (&data)[8], int start, int length) {
  return extract(load_le64(data), start, length);
}

int32_t get_signed(const uint8_t (&data)[8], int start, int length) {
  const uint32_t v = get_unsigned(data, start, length);
  return length >= 32 || length < 1 ? static_cast<int32_t>(v) : sign_extend(v, length);
}

void put_unsigned(uint8_t (&data)[8], int start, int length, uint32_t raw) {
  store_le64(data, insert(load_le64(data), start, length, raw));
}

void put_signed(uint8_t (&data)[8], int start, int length, int32_t raw) {
  put_unsigned(data, start, length, static_cast<uint32_t>(raw));
}

}  // namespace kingpin::can
