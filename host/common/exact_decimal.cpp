#include "common/exact_decimal.hpp"

namespace kingpin::host {
namespace {

constexpr int kMaxScale = 18;

bool pow10(int n, int64_t& out) {
  if (n < 0 || n > kMaxScale) return false;
  out = 1;
  for (int i = 0; i < n; ++i) out *= 10;
  return true;
}

bool mul(int64_t a, int64_t b, int64_t& out) { return !__builtin_mul_overflow(a, b, &out); }
bool add(int64_t a, int64_t b, int64_t& out) { return !__builtin_add_overflow(a, b, &out); }

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::optional<Decimal> parse_decimal(const std::string& s) {
  size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  std::string digits;
  int frac = 0;
  bool any = false;
  while (i < s.size() && is_digit(s[i])) {
    digits += s[i++];
    any = true;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_digit(s[i])) {
      digits += s[i++];
      ++frac;
      any = true;
    }
  }
  if (!any) return std::nullopt;
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    const bool negative_exponent = i < s.size() && s[i] == '-';
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (i >= s.size() || !is_digit(s[i])) return std::nullopt;
    // Saturated: beyond 10^6 nothing fits whichever the sign.
    for (; i < s.size() && is_digit(s[i]); ++i)
      if (exponent < 1000000) exponent = exponent * 10 + (s[i] - '0');
    if (negative_exponent) exponent = -exponent;
  }
  if (i != s.size()) return std::nullopt;
  // Leading zeros do not count as significant digits, nor do trailing zeros
  // of the fraction beyond 18 digits (the scale written is kept otherwise:
  // "0.250" keeps 3 decimals).
  const size_t first = digits.find_first_not_of('0');
  digits = first == std::string::npos ? "0" : digits.substr(first);
  while (digits.size() > 18 && frac > 0 && digits.back() == '0') {
    digits.pop_back();
    --frac;
  }
  if (digits.size() > 18) return std::nullopt;
  int64_t mantissa = 0;
  for (char c : digits) mantissa = mantissa * 10 + (c - '0');
  long scale = frac - exponent;
  if (mantissa == 0 && scale < 0) scale = 0;  // 0e999999
  // Fold a negative scale (1e3) into the mantissa; drop trailing zeros of a
  // scale beyond what we keep (1.500000000000000000000 is still 1.5).
  while (scale < 0) {
    if (!mul(mantissa, 10, mantissa)) return std::nullopt;
    ++scale;
  }
  while (scale > kMaxScale && mantissa % 10 == 0 && mantissa != 0) {
    mantissa /= 10;
    --scale;
  }
  if (mantissa == 0) scale = scale > kMaxScale ? 0 : scale;
  if (scale > kMaxScale) return std::nullopt;
  return Decimal{negative ? -mantissa : mantissa, static_cast<int>(scale)};
}

DecimalRefusal why_not_decimal(const std::string& s) {
  size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  long before_point = 0;  // digits before the point
  long first = -1;        // index among all digits of the first non-zero one
  long n = 0;
  for (; i < s.size() && is_digit(s[i]); ++i, ++n, ++before_point)
    if (first < 0 && s[i] != '0') first = n;
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && is_digit(s[i]); ++i, ++n)
      if (first < 0 && s[i] != '0') first = n;
  if (n == 0) return DecimalRefusal::not_a_number;
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    const bool negative = i < s.size() && s[i] == '-';
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (i >= s.size() || !is_digit(s[i])) return DecimalRefusal::not_a_number;
    for (; i < s.size() && is_digit(s[i]); ++i)
      if (exponent < 1000000) exponent = exponent * 10 + (s[i] - '0');
    if (negative) exponent = -exponent;
  }
  if (i != s.size()) return DecimalRefusal::not_a_number;
  if (first < 0) return DecimalRefusal::too_precise;  // zero with an absurd exponent
  // The power of ten of the leading significant digit.
  const long magnitude = before_point - 1 - first + exponent;
  return magnitude >= kMaxScale ? DecimalRefusal::too_large : DecimalRefusal::too_precise;
}

std::string format_decimal(int64_t mantissa, int scale) {
  const bool negative = mantissa < 0;
  // Digits of |mantissa| without negating INT64_MIN.
  std::string digits;
  uint64_t u =
      negative ? static_cast<uint64_t>(-(mantissa + 1)) + 1u : static_cast<uint64_t>(mantissa);
  do {
    digits.insert(digits.begin(), static_cast<char>('0' + u % 10));
    u /= 10;
  } while (u != 0);
  if (scale > 0) {
    const size_t need = static_cast<size_t>(scale) + 1;
    if (digits.size() < need) digits.insert(0, need - digits.size(), '0');
    digits.insert(digits.size() - static_cast<size_t>(scale), 1, '.');
  }
  return negative ? "-" + digits : digits;
}

std::optional<int64_t> round_scaled(const Decimal& d, int64_t num, int64_t den) {
  if (den <= 0) return std::nullopt;
  // d * num / den = mantissa * num / (den * 10^scale), in 128 bits: an
  // 18-digit mantissa times 10^6 (seconds to microseconds) exceeds int64
  // although the quotient fits.
  __extension__ typedef __int128 Wide;  // GCC and clang on 64-bit hosts
  int64_t p = 0;
  if (!pow10(d.scale, p)) return std::nullopt;
  const Wide n = static_cast<Wide>(d.mantissa) * num;  // |n| < 2^126
  const Wide q = static_cast<Wide>(den) * p;           // 0 < q < 2^126
  Wide quotient = n / q;
  const Wide r = n % q;  // same sign as n
  const Wide twice = r < 0 ? -r : r;
  if (twice >= q - twice) quotient += n < 0 ? -1 : 1;  // ties away from zero
  if (quotient > INT64_MAX || quotient < INT64_MIN) return std::nullopt;
  return static_cast<int64_t>(quotient);
}

std::optional<Decimal> exact_ratio(int64_t raw, int64_t num, int64_t den) {
  if (den <= 0) return std::nullopt;
  for (int k = 0; k <= kMaxScale; ++k) {
    int64_t p = 0;
    pow10(k, p);
    if (p % den != 0) continue;
    int64_t m = 0;
    if (!mul(raw, num, m) || !mul(m, p / den, m)) return std::nullopt;
    return Decimal{m, k};
  }
  return std::nullopt;
}

std::optional<Decimal> scale_raw(int64_t raw, const Decimal& factor, const Decimal& offset) {
  const int scale = factor.scale > offset.scale ? factor.scale : offset.scale;
  int64_t pf = 0;
  int64_t po = 0;
  pow10(scale - factor.scale, pf);
  pow10(scale - offset.scale, po);
  int64_t a = 0;
  int64_t b = 0;
  int64_t sum = 0;
  if (!mul(raw, factor.mantissa, a) || !mul(a, pf, a) || !mul(offset.mantissa, po, b) ||
      !add(a, b, sum))
    return std::nullopt;
  return Decimal{sum, scale};
}

}  // namespace kingpin::host
