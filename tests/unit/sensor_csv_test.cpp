// `kingpin sensors --csv`: rows to frame sets, exact rounding of decimal
// millimetres to the 0.01 mm signal, not-available values, and one-line
// errors naming the file and line for each kind of bad input.
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "can/messages.hpp"
#include "common/input_error.hpp"
#include "sensors/sensor_csv.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::InputError;
using kingpin::host::read_sensor_csv;
using kingpin::host::SensorCsvRow;

namespace {

class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    char name[] = "/tmp/kingpin-csv-test-XXXXXX";
    const int fd = mkstemp(name);
    if (fd >= 0) close(fd);
    path_ = name;
    std::ofstream(path_) << text;
  }
  ~TempFile() { remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

const std::string kHeader = "time_s,fl_mm,fr_mm,rl_mm,rr_mm,rack_mm\n";

// The error reading `text`, with the temporary file's name replaced by "F".
std::string error_of(const std::string& text) {
  TempFile f(text);
  try {
    read_sensor_csv(f.path());
  } catch (const InputError& e) {
    std::string m = e.what();
    if (m.compare(0, f.path().size(), f.path()) == 0) m = "F" + m.substr(f.path().size());
    return m;
  }
  return "";
}

bool starts_with(const std::string& s, const std::string& head) {
  return s.compare(0, head.size(), head) == 0;
}
bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_GROUP(SensorCsv){};

TEST(SensorCsv, RowsBecomeFrameSetsInSlotOrder) {
  TempFile f(kHeader + "0,1.5,-2.25,0.005,-0.005,12.345\n0.01 , 327.67 ,-327.67,,0,1e1\r\n\n");
  const std::vector<SensorCsvRow> rows = read_sensor_csv(f.path());
  LONGS_EQUAL(2, rows.size());
  UNSIGNED_LONGLONGS_EQUAL(0, rows[0].cycle.time_us);
  LONGS_EQUAL(2, rows[0].line);
  // Slot order: rack, FL, FR, RL, RR; ties round away from zero exactly
  // (12.345 is 1235, though the nearest double is below the tie).
  const int32_t want0[5] = {1235, 150, -225, 1, -1};
  for (int s = 0; s < 5; ++s) LONGS_EQUAL(want0[s], rows[0].cycle.raw[s]);
  UNSIGNED_LONGLONGS_EQUAL(10000, rows[1].cycle.time_us);
  LONGS_EQUAL(3, rows[1].line);
  const int32_t want1[5] = {1000, 32767, -32767, kingpin::can::kNotAvailable, 0};
  for (int s = 0; s < 5; ++s) LONGS_EQUAL(want1[s], rows[1].cycle.raw[s]);
}

TEST(SensorCsv, ErrorsNameTheFileAndLine) {
  CHECK(starts_with(error_of("time,fl,fr,rl,rr,rack\n0,0,0,0,0,0\n"),
                    "F:1: expected the header time_s,fl_mm"));
  CHECK(starts_with(error_of(""), "F:1: empty file"));
  CHECK(starts_with(error_of(kHeader), "F:1: no data rows"));
  CHECK(starts_with(error_of(kHeader + "0,0,0,0,0\n"), "F:2: expected 6 comma-separated fields"));
  CHECK(starts_with(error_of(kHeader + "0,0,0,0,0,0,0\n"), "F:2: expected 6"));
  CHECK(starts_with(error_of(kHeader + "0,0,0,abc,0,0\n"), "F:2: rl_mm 'abc' is not a number"));
  CHECK(starts_with(error_of(kHeader + "x,0,0,0,0,0\n"), "F:2: time_s 'x' is not a number"));
  CHECK(starts_with(error_of(kHeader + "-0.01,0,0,0,0,0\n"), "F:2: time_s -0.01 must lie between"));
  const std::string repeated = error_of(kHeader + "0,0,0,0,0,0\n0.01,0,0,0,0,0\n0.01,0,0,0,0,0\n");
  CHECK_TEXT(starts_with(repeated, "F:4: time_s 0.01 is not after the previous row's (line 3)"),
             repeated.c_str());
  CHECK(starts_with(error_of(kHeader + "0.5,0,0,0,0,0\n0.4,0,0,0,0,0\n"),
                    "F:3: time_s 0.4 is not after"));
  // Equal at microsecond resolution is not later.
  CHECK(
      starts_with(error_of(kHeader + "0.000001,0,0,0,0,0\n0.0000012,0,0,0,0,0\n"), "F:3: time_s"));
}

TEST(SensorCsv, ValuesOutsideTheSignalAreRefusedNeverClamped) {
  const std::string high = error_of(kHeader + "0,0,0,0,0,0\n0.01,327.676,0,0,0,0\n");
  CHECK_TEXT(
      starts_with(high, "F:3: fl_mm 327.676 mm at time_s 0.01 is outside the signal's range"),
      high.c_str());
  CHECK(starts_with(error_of(kHeader + "0,0,0,0,0,-327.68\n"), "F:2: rack_mm -327.68 mm"));
  CHECK(contains(error_of(kHeader + "0,0,0,0,1e30,0\n"), "rr_mm"));
  CHECK(error_of(kHeader + "0,327.674,-327.674,0,0,0\n").empty());  // rounds to +-327.67
}
