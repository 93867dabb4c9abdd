// Numbers of a DBC file, exactly: a factor, offset or value-table key is
// mantissa x 10^-scale with a mantissa of any size (GMP), so factors with
// more than 18 significant digits, huge offsets and 64-bit raw values are
// scaled without rounding. The int64 decimals of common/exact_decimal.hpp
// are enough for the sensor CSV; a DBC from another team is not.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace kingpin::host {

struct DbcNumber {
  mpz_class mantissa;
  int scale = 0;  // decimals, 0..kMaxDbcScale
};

// The most decimals a DBC number may carry (1e-1000): more is refused, so a
// hostile exponent cannot ask for a number of a billion digits.
constexpr int kMaxDbcScale = 1000;

// "12.34", "-0.002", "+5", ".5", "5.", "1E-005", "2.5e+2"; nullopt for
// anything else (hex, inf, nan, spaces), an exponent beyond +-1000, or a
// number that needs more than kMaxDbcScale decimals (0.000...1 with 1001
// digits after the point, 1.5e-1000). Trailing zeros are kept: "0.10" has
// scale 2. When it refuses, `why` (if given) says which, as the end of a
// message "factor '1e-5000' <why>": "is not a decimal number", "has an
// exponent beyond -1000..1000", "needs 1001 decimals; a DBC number may have
// at most 1000".
std::optional<DbcNumber> parse_dbc_number(std::string_view text, std::string* why = nullptr);

// An integer of up to kMaxDbcIntegerDigits digits ("-32768",
// "18446744073709551615"); nullopt otherwise.
constexpr size_t kMaxDbcIntegerDigits = 40;
std::optional<mpz_class> parse_dbc_integer(std::string_view text);

// The number at `scale` decimals (scale >= n.scale): its mantissa times
// 10^(scale - n.scale).
mpz_class mantissa_at(const DbcNumber& n, int scale);

// a < b, exactly.
bool less(const DbcNumber& a, const DbcNumber& b);

bool is_one(const DbcNumber& n);
bool is_zero(const DbcNumber& n);

}  // namespace kingpin::host
