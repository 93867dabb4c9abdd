// Exact decimals: parsing without binary floating point, printing with the
// scale's decimals, and rounding to a signal's step with ties away from
// zero, checked against values worked by hand.
#include <stdint.h>

#include <optional>
#include <string>

#include "common/exact_decimal.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::Decimal;
using kingpin::host::exact_ratio;
using kingpin::host::format_decimal;
using kingpin::host::parse_decimal;
using kingpin::host::round_scaled;
using kingpin::host::scale_raw;

namespace {

void check_parse(const char* text, int64_t mantissa, int scale) {
  const std::optional<Decimal> d = parse_decimal(text);
  CHECK_TEXT(d.has_value(), text);
  LONGLONGS_EQUAL_TEXT(mantissa, d->mantissa, text);
  LONGS_EQUAL_TEXT(scale, d->scale, text);
}

}  // namespace

TEST_GROUP(ExactDecimal){};

TEST(ExactDecimal, ParsesPlainAndExponentForms) {
  check_parse("12.34", 1234, 2);
  check_parse("-0.002", -2, 3);
  check_parse("+5", 5, 0);
  check_parse(".5", 5, 1);
  check_parse("5.", 5, 0);
  check_parse("1e-3", 1, 3);
  check_parse("2.5E+2", 250, 0);
  check_parse("007.250", 7250, 3);
  check_parse("-0", 0, 0);
}

TEST(ExactDecimal, RefusesWhatIsNotADecimal) {
  for (const char* bad : {"", " 1", "1 ", "1,5", "0x10", "inf", "nan", "1e", "e3", ".", "-",
                          "1.2.3", "1234567890123456789"})
    CHECK_TEXT(!parse_decimal(bad).has_value(), bad);
}

TEST(ExactDecimal, TrailingZerosBeyondEighteenDigitsAreNotSignificant) {
  // The written scale is kept where it fits; beyond 18 digits the
  // fraction's trailing zeros go first (the value stays 1.5).
  check_parse("1.500000000000000000000", 150000000000000000, 17);
  check_parse("0.250", 250, 3);
  check_parse("120000000000000000.000000", 120000000000000000, 0);
  check_parse("1e00001", 10, 0);  // leading zeros of an exponent are fine
  check_parse("0e999999", 0, 0);
  CHECK(!parse_decimal("1.0000000000000000001").has_value());  // 20 significant digits
}

TEST(ExactDecimal, SaysWhyATextIsNotAnExactDecimal) {
  using kingpin::host::DecimalRefusal;
  using kingpin::host::why_not_decimal;
  for (const char* text :
       {"", "abc", "1,5", "0x10", "inf", "nan", "1e", "e3", ".", "-", "1.2.3", "5mm", "1e+"})
    CHECK_TEXT(why_not_decimal(text) == DecimalRefusal::not_a_number, text);
  for (const char* text :
       {"1e300", "-1e19", "12345678901234567890", "1e999999999999", "99999999999999999999.5"})
    CHECK_TEXT(why_not_decimal(text) == DecimalRefusal::too_large, text);
  for (const char* text :
       {"1e-300", "0.0000000000000000001", "1.0000000000000000001", "123456789.0123456789"})
    CHECK_TEXT(why_not_decimal(text) == DecimalRefusal::too_precise, text);
}

TEST(ExactDecimal, FormatsWithExactlyTheScalesDecimals) {
  STRCMP_EQUAL("12.34", format_decimal(1234, 2).c_str());
  STRCMP_EQUAL("-0.005", format_decimal(-5, 3).c_str());
  STRCMP_EQUAL("0.00", format_decimal(0, 2).c_str());
  STRCMP_EQUAL("-327.68", format_decimal(-32768, 2).c_str());
  STRCMP_EQUAL("42", format_decimal(42, 0).c_str());
  STRCMP_EQUAL("-9223372036854775808", format_decimal(INT64_MIN, 0).c_str());
}

TEST(ExactDecimal, RoundsToTheStepWithTiesAwayFromZero) {
  // mm to 0.01 mm: value * 100 / 1.
  LONGLONGS_EQUAL(1, *round_scaled(*parse_decimal("0.005"), 100, 1));
  LONGLONGS_EQUAL(-1, *round_scaled(*parse_decimal("-0.005"), 100, 1));
  LONGLONGS_EQUAL(0, *round_scaled(*parse_decimal("0.00499"), 100, 1));
  LONGLONGS_EQUAL(123, *round_scaled(*parse_decimal("1.234"), 100, 1));
  LONGLONGS_EQUAL(
      1235, *round_scaled(*parse_decimal("12.345"), 100, 1));  // a binary double has 12.3449999
  LONGLONGS_EQUAL(-32767, *round_scaled(*parse_decimal("-327.67"), 100, 1));
  // seconds to microseconds
  LONGLONGS_EQUAL(1500000, *round_scaled(*parse_decimal("1.5"), 1000000, 1));
  LONGLONGS_EQUAL(1, *round_scaled(*parse_decimal("0.0000005"), 1000000, 1));
  CHECK(!round_scaled(*parse_decimal("1e18"), 100, 1).has_value());  // overflows
}

TEST(ExactDecimal, ScalesPastInt64WhenTheResultFits) {
  // kingpin's own log timestamps: 16 digits times 10^6 exceed 2^63 on the way.
  LONGLONGS_EQUAL(1700000000123400, *round_scaled(*parse_decimal("1700000000.1234"), 1000000, 1));
  LONGLONGS_EQUAL(1700000000123457,
                  *round_scaled(*parse_decimal("1700000000.1234565"), 1000000, 1));  // tie: away
  LONGLONGS_EQUAL(-9999999999999999,
                  *round_scaled(*parse_decimal("-9999999999.999999"), 1000000, 1));
  LONGLONGS_EQUAL(8999999999999999991, *round_scaled(*parse_decimal("999999999999999999"), 9, 1));
  CHECK(!round_scaled(*parse_decimal("999999999999999999"), 10, 1).has_value());
  CHECK(!round_scaled(*parse_decimal("-999999999999999999"), 10, 1).has_value());
  LONGLONGS_EQUAL(1000000, *round_scaled(*parse_decimal("0.999999999999999999"), 1000000, 1));
}

TEST(ExactDecimal, RatiosWithDenominatorsThatDivideAPowerOfTen) {
  const Decimal toe = *exact_ratio(7, 1, 500);  // 7 x 0.002 = 0.014
  STRCMP_EQUAL("0.014", format_decimal(toe).c_str());
  STRCMP_EQUAL("-1.234", format_decimal(*exact_ratio(-1234, 1, 1000)).c_str());
  STRCMP_EQUAL("-0.05", format_decimal(*exact_ratio(-5, 1, 100)).c_str());
  STRCMP_EQUAL("3", format_decimal(*exact_ratio(3, 1, 1)).c_str());
  CHECK(!exact_ratio(1, 1, 3).has_value());  // 1/3 has no finite decimal
}

TEST(ExactDecimal, ScalesRawValuesWithFactorAndOffset) {
  // 250 x 0.5 + (-40) = 85.0; -3 x 0.01 + 0.125 = 0.095
  STRCMP_EQUAL(
      "85.0",
      format_decimal(*scale_raw(250, *parse_decimal("0.5"), *parse_decimal("-40"))).c_str());
  STRCMP_EQUAL(
      "0.095",
      format_decimal(*scale_raw(-3, *parse_decimal("0.01"), *parse_decimal("0.125"))).c_str());
  CHECK(!scale_raw(INT64_MAX, *parse_decimal("10"), *parse_decimal("0")).has_value());
}
