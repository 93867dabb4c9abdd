#include "sensors/sensor_csv.hpp"

#include <fstream>

#include "can/messages.hpp"
#include "common/exact_decimal.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"

namespace kingpin::host {
namespace {

constexpr const char* kHeader = "time_s,fl_mm,fr_mm,rl_mm,rr_mm,rack_mm";
constexpr const char* kColumns[6] = {"time_s", "fl_mm", "fr_mm", "rl_mm", "rr_mm", "rack_mm"};
// CSV column (1..5) -> slot (rack first).
constexpr int kSlotOfColumn[6] = {-1, 1, 2, 3, 4, 0};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  size_t from = 0;
  for (;;) {
    const size_t comma = line.find(',', from);
    out.push_back(
        trim(line.substr(from, comma == std::string::npos ? std::string::npos : comma - from)));
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

}  // namespace

std::vector<SensorCsvRow> read_sensor_csv(const std::string& path) {
  std::ifstream in;
  open_input(in, path, "the CSV file");
  return read_sensor_csv(in, path);
}

std::vector<SensorCsvRow> read_sensor_csv(std::istream& in, const std::string& path) {
  const auto fail = [&](int line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
  };
  // A value parse_decimal() refused for a reason other than its size.
  const auto refuse = [&](int line, const std::string& column, const std::string& v) {
    fail(line, column + " '" + v + "' " +
                   (why_not_decimal(v) == DecimalRefusal::not_a_number
                        ? "is not a number"
                        : "has more than 18 significant digits or decimals"));
  };
  std::string text;
  int line = 0;
  if (!std::getline(in, text)) fail(1, std::string("empty file; expected the header ") + kHeader);
  ++line;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // a UTF-8 byte-order mark
  std::vector<std::string> header = split(text);
  if (header.size() != 6 || [&] {
        for (int i = 0; i < 6; ++i)
          if (header[static_cast<size_t>(i)] != kColumns[i]) return true;
        return false;
      }())
    fail(1, "expected the header " + std::string(kHeader) + ", got '" + trim(text) + "'");

  std::vector<SensorCsvRow> rows;
  while (std::getline(in, text)) {
    ++line;
    if (trim(text).empty()) continue;
    const std::vector<std::string> f = split(text);
    if (f.size() != 6)
      fail(line, "expected 6 comma-separated fields (" + std::string(kHeader) + "), got " +
                     std::to_string(f.size()));
    SensorCsvRow row = {};
    row.line = line;
    const auto t = parse_decimal(f[0]);
    if (!t && why_not_decimal(f[0]) != DecimalRefusal::too_large) refuse(line, "time_s", f[0]);
    const auto us = t ? round_scaled(*t, 1000000, 1) : std::nullopt;
    if (!us || *us < 0 || *us > int64_t{1000000000} * 1000000)
      fail(line, "time_s " + f[0] + " must lie between 0 and 1e9 s");
    row.cycle.time_us = static_cast<uint64_t>(*us);
    if (!rows.empty() && row.cycle.time_us <= rows.back().cycle.time_us)
      fail(line, "time_s " + f[0] + " is not after the previous row's (line " +
                     std::to_string(rows.back().line) +
                     "): times must increase strictly (to the microsecond)");
    for (int c = 1; c < 6; ++c) {
      const std::string& v = f[static_cast<size_t>(c)];
      int32_t raw = can::kNotAvailable;
      if (!v.empty()) {
        const auto d = parse_decimal(v);
        if (!d && why_not_decimal(v) != DecimalRefusal::too_large) refuse(line, kColumns[c], v);
        const auto r =
            d ? round_scaled(*d, can::signal::kTravel.factor_den, can::signal::kTravel.factor_num)
              : std::nullopt;
        if (!r || *r > INT16_MAX || *r <= can::kNotAvailable)
          fail(line, std::string(kColumns[c]) + " " + v + " mm at time_s " + f[0] +
                         " is outside the signal's range -327.67..327.67 mm");
        raw = static_cast<int32_t>(*r);
      }
      row.cycle.raw[kSlotOfColumn[c]] = raw;
    }
    rows.push_back(row);
  }
  if (in.bad()) fail(line, "read error");
  if (rows.empty()) fail(line, "no data rows after the header");
  return rows;
}

}  // namespace kingpin::host
