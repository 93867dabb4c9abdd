// candump's default output (log2long writes it too), any -t, -x, -a:
//   (1700000000.123456)  vcan0  120   [8]  D2 04 00 00 00 00 00 66   '.......f'
//   (2023-11-14 22:13:20.123456)  can0  TX B -  123  [12]  11 22 ... (CAN FD)
//     vcan0  12345678   [2]  01 02
//     vcan0  120   [8]  remote request
//     vcan0  20000080   [8]  00 00 00 00 00 00 00 00   ERRORFRAME
#include <string>

#include "canlog/log_formats.hpp"
#include "canlog/log_text.hpp"
#include "common/input_error.hpp"
#include "common/printable.hpp"

namespace kingpin::host {
namespace {

constexpr size_t kMaxFields = 80;  // ID, length, 64 bytes, ascii, flags

const char* const kShape =
    " (candump's output: [(TIME)] IFACE ID [LEN] BYTES, e.g. '(1700000000.123456)  vcan0  120   "
    "[8]  D2 04 00 00 00 00 00 66')";

bool flag_field(std::string_view f) {
  return f == "-" || f == "B" || f == "E" || f == "S" || f == "R";
}

}  // namespace

bool parse_candump_output_line(std::string_view line, CandumpOutputState& state, LogFrame& out) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const bool indented_by_tab = !line.empty() && line[0] == '\t';
  size_t first = 0;
  while (first < line.size() && is_blank(line[first])) ++first;
  if (first == line.size() || line[first] == '#') return false;
  if (indented_by_tab && state.after_error_frame) return false;  // candump -e's error details
  state.after_error_frame = false;
  line = line.substr(first);
  out.clear();
  if (line[0] == '(') {
    const size_t close = line.find(')');
    if (close == std::string_view::npos)
      throw InputError("timestamp without its ')'" + std::string(kShape));
    const std::string_view text = line.substr(1, close - 1);
    std::string impossible;  // a date of the right form that does not exist
    if (!parse_seconds(text, true, out.time_us) && !parse_date_time(text, out.time_us, &impossible))
      throw InputError("timestamp '" + printable(text) + "': " +
                       (impossible.empty() ? "expected SECONDS.FRACTION or YYYY-MM-DD "
                                             "HH:MM:SS.FRACTION (candump -t a, A, d or z)"
                                           : impossible));
    out.timestamp.assign(text.data(), text.size());
    line = line.substr(close + 1);
  }
  std::string_view f[kMaxFields];
  const size_t n = split_fields(line, f, kMaxFields);
  if (n > kMaxFields) throw InputError("too many fields for a CAN frame" + std::string(kShape));
  size_t i = 0;
  if (n < 3)
    throw InputError("expected INTERFACE ID [LEN] ..." + std::string(kShape) + ", got '" +
                     printable(line, 80) + "'");
  if (f[i].size() > 15)
    throw InputError("interface name '" + printable(f[i]) + "' is longer than 15 characters");
  out.iface.assign(f[i].data(), f[i].size());
  ++i;
  if ((f[i] == "RX" || f[i] == "TX") && i + 2 < n && flag_field(f[i + 1]) && flag_field(f[i + 2])) {
    if (f[i + 1] == "B") out.fd_flags |= 1;  // candump -x: "B -", "- E", "B E"
    if (f[i + 2] == "E") out.fd_flags |= 2;
    i += 3;
  }
  if (i + 1 >= n) throw InputError("expected ID [LEN] after the interface" + std::string(kShape));
  try {
    parse_candump_id(f[i++], out);
  } catch (const InputError& e) {
    throw InputError(e.what() + std::string(kShape));
  }
  if (out.kind == FrameKind::error) state.after_error_frame = true;
  // [8] classic, [12] (two digits) CAN FD, {F} a classic raw DLC (candump -8).
  const std::string_view len = f[i++];
  int bytes = -1;
  bool fd = false;
  if (len.size() == 3 && len[0] == '[' && len[2] == ']' && len[1] >= '0' && len[1] <= '8') {
    bytes = len[1] - '0';
  } else if (len.size() == 3 && len[0] == '{' && len[2] == '}' && hex_value(len[1]) >= 0) {
    bytes = hex_value(len[1]) > 8 ? 8 : hex_value(len[1]);
  } else if (len.size() == 4 && len[0] == '[' && len[3] == ']' && all_digits(len.substr(1, 2))) {
    bytes = (len[1] - '0') * 10 + (len[2] - '0');
    fd = true;
    if (!valid_fd_length(bytes))
      throw InputError("CAN FD length " + printable(len) +
                       ": a CAN FD frame holds 0..8, 12, 16, 20, 24, 32, 48 or 64 bytes");
  } else {
    throw InputError("length '" + printable(len) +
                     "': expected [0]..[8], {0}..{F} (candump -8's raw DLC), or [NN] for CAN FD" +
                     std::string(kShape));
  }
  if (!fd && i + 1 < n && f[i] == "remote" && f[i + 1] == "request") {
    if (out.kind == FrameKind::error) throw InputError("a remote error frame");
    out.kind = FrameKind::remote;
    out.frame.dlc = static_cast<uint8_t>(bytes);
    if (i + 2 != n) throw InputError("unexpected text after 'remote request'");
    return true;
  }
  uint8_t* data = fd ? out.fd_data.data() : out.frame.data;
  for (int b = 0; b < bytes; ++b, ++i) {
    if (i >= n)
      throw InputError("expected " + std::to_string(bytes) + " data bytes, got " +
                       std::to_string(b));
    if (f[i].size() == 8 && f[i].find_first_not_of("01") == std::string_view::npos)
      throw InputError("data bytes in binary (candump -b/-B): not supported; log with candump -l");
    if (f[i].size() != 2 || hex_value(f[i][0]) < 0 || hex_value(f[i][1]) < 0)
      throw InputError("data byte '" + printable(f[i]) + "': expected two hex digits");
    data[b] = static_cast<uint8_t>(hex_value(f[i][0]) * 16 + hex_value(f[i][1]));
  }
  // What may follow: candump -a's '...' and an error frame's ERRORFRAME.
  if (i < n && f[i] == "ERRORFRAME") ++i;
  if (i < n && f[i][0] != '\'')
    throw InputError("unexpected text after the " + std::to_string(bytes) + " data bytes: '" +
                     printable(f[i]) + "'");
  if (fd) {
    if (out.kind == FrameKind::error) throw InputError("a CAN FD error frame");
    out.kind = FrameKind::fd;
    out.fd_length = static_cast<uint8_t>(bytes);
  } else {
    out.frame.dlc = static_cast<uint8_t>(bytes);
  }
  return true;
}

}  // namespace kingpin::host
