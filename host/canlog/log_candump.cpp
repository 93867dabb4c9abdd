// candump -l / -L lines: (1700000000.123456) vcan0 120#D204000000000066
#include <string>

#include "canlog/log_formats.hpp"
#include "canlog/log_text.hpp"
#include "common/input_error.hpp"
#include "common/printable.hpp"

namespace kingpin::host {
namespace {

// Hex byte pairs, optionally '.'-separated, into `out`; returns the count
// or -1 when the text is not that; more than `max` bytes is -2.
int parse_hex_bytes(std::string_view data, uint8_t* out, int max) {
  int bytes = 0;
  size_t i = 0;
  bool after_byte = false;  // a '.' may separate two bytes
  while (i < data.size()) {
    if (data[i] == '.' && after_byte && i + 1 < data.size()) {
      ++i;
      after_byte = false;
      continue;
    }
    if (i + 1 >= data.size() || hex_value(data[i]) < 0 || hex_value(data[i + 1]) < 0) return -1;
    if (bytes == max) return -2;
    out[bytes++] = static_cast<uint8_t>(hex_value(data[i]) * 16 + hex_value(data[i + 1]));
    i += 2;
    after_byte = true;
  }
  return bytes;
}

void parse_frame(std::string_view token, LogFrame& out) {
  const size_t hash = token.find('#');
  if (hash == std::string_view::npos)
    throw InputError("expected ID#DATA, got '" + printable(token) + "'");
  const std::string_view data = token.substr(hash + 1);
  parse_candump_id(token.substr(0, hash), out);
  if (!data.empty() && data[0] == '#') {  // CAN FD: ID##<flags><data>
    if (data.size() < 2 || hex_value(data[1]) < 0)
      throw InputError("'" + printable(token) +
                       "': expected ID##FDATA for a CAN FD frame (F: one hex digit of flags)");
    out.kind = FrameKind::fd;
    out.fd_flags = static_cast<uint8_t>(hex_value(data[1]));
    const int n = parse_hex_bytes(data.substr(2), out.fd_data.data(), 64);
    if (n == -2)
      throw InputError("CAN FD data '" + printable(data.substr(2)) + "': more than 64 bytes");
    if (n < 0)
      throw InputError("CAN FD data '" + printable(data.substr(2)) + "': expected hex byte pairs");
    if (!valid_fd_length(n))
      throw InputError("CAN FD data of " + std::to_string(n) +
                       " bytes: a CAN FD frame holds 0..8, 12, 16, 20, 24, 32, 48 or 64");
    out.fd_length = static_cast<uint8_t>(n);
    return;
  }
  if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {  // remote: ID#R[LEN]
    out.kind = FrameKind::remote;
    if (data.size() == 2 && data[1] >= '0' && data[1] <= '8')
      out.frame.dlc = static_cast<uint8_t>(data[1] - '0');
    else if (data.size() != 1)
      throw InputError("'" + printable(token) +
                       "': expected ID#R or ID#R0..ID#R8 for a remote frame");
    return;
  }
  if (data.find('_') != std::string_view::npos)
    throw InputError("'" + printable(token) +
                     "' has a raw DLC suffix (_X): only DLC 0..8 is supported");
  const int n = parse_hex_bytes(data, out.frame.data, 8);
  if (n == -2)
    throw InputError("data '" + printable(data) +
                     "': more than 8 bytes (a classic frame holds 0..8; CAN FD is ID##FDATA)");
  if (n < 0)
    throw InputError("data '" + printable(data) +
                     "': expected hex byte pairs, e.g. D204000000000066");
  out.frame.dlc = static_cast<uint8_t>(n);
}

}  // namespace

void parse_candump_id(std::string_view id, LogFrame& out) {
  constexpr uint32_t kErrorFlag = 0x20000000u;  // CAN_ERR_FLAG
  if (id.size() != 3 && id.size() != 8)
    throw InputError("identifier '" + printable(id) +
                     "': expected 3 hex digits (standard) or 8 (extended)");
  uint32_t value = 0;
  if (!parse_hex_u32(id, value))
    throw InputError("identifier '" + printable(id) + "' is not hexadecimal");
  out.extended = id.size() == 8;
  if (!out.extended && value > 0x7FFu)
    throw InputError("identifier '" + printable(id) +
                     "' exceeds 7FF, the largest standard identifier");
  if (out.extended && (value & kErrorFlag) != 0) {
    out.kind = FrameKind::error;  // candump -e: the class is in the ID, details in the data
    value &= ~kErrorFlag;
  }
  if (out.extended && value > 0x1FFFFFFFu)
    throw InputError("identifier '" + printable(id) +
                     "' exceeds 1FFFFFFF, the largest extended identifier");
  out.frame.id = value;
}

bool parse_candump_log_line(std::string_view line, LogFrame& out) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::string_view f[5];
  const size_t n = split_fields(line, f, 5);
  if (n == 0 || f[0][0] == '#') return false;
  out.clear();
  const std::string_view ts = f[0];
  if (ts.size() < 2 || ts.front() != '(' || ts.back() != ')')
    throw InputError("expected a timestamp '(SECONDS.MICROSECONDS)' first, got '" + printable(ts) +
                     "' (candump -l/-L format: (1700000000.123456) vcan0 120#D204000000000066)");
  const std::string_view text = ts.substr(1, ts.size() - 2);
  if (!parse_seconds(text, true, out.time_us))
    throw InputError(
        "timestamp '" + printable(text) +
        "': expected SECONDS.FRACTION (digits, up to 12 before and 9 after the point)");
  out.timestamp.assign(text.data(), text.size());
  if (n < 3)
    throw InputError("expected '(TIMESTAMP) INTERFACE ID#DATA' (candump -l/-L format), got '" +
                     printable(line, 80) + "'");
  if (n > 4 || (n == 4 && f[3] != "R" && f[3] != "T")) {
    // The first field that may not be there: a direction (R, T) may.
    const std::string_view extra = n > 4 && (f[3] == "R" || f[3] == "T") ? f[4] : f[3];
    throw InputError("unexpected text after the frame: '" + printable(extra) + "'");
  }
  if (f[1].size() > 15)
    throw InputError("interface name '" + printable(f[1]) + "' is longer than 15 characters");
  out.iface.assign(f[1].data(), f[1].size());
  parse_frame(f[2], out);
  return true;
}

std::optional<LogFrame> parse_log_line(const std::string& line) {
  LogFrame f;
  if (!parse_candump_log_line(line, f)) return std::nullopt;
  return f;
}

}  // namespace kingpin::host
