#include "canlog/dbc_number.hpp"

#include <utility>

namespace kingpin::host {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

mpz_class pow10(int n) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(n));
  return p;
}

}  // namespace

std::optional<DbcNumber> parse_dbc_number(std::string_view s, std::string* why) {
  const auto refuse = [why](std::string reason) -> std::optional<DbcNumber> {
    if (why != nullptr) *why = std::move(reason);
    return std::nullopt;
  };
  const auto not_a_number = [&refuse] { return refuse("is not a decimal number"); };
  size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  std::string digits;
  long frac = 0;
  while (i < s.size() && is_digit(s[i])) digits += s[i++];
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_digit(s[i])) {
      digits += s[i++];
      ++frac;
    }
  }
  if (digits.empty()) return not_a_number();
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) exp_negative = s[i++] == '-';
    if (i >= s.size() || !is_digit(s[i])) return not_a_number();
    bool too_large = false;  // read on: "1e99999x" is no number at all
    while (i < s.size() && is_digit(s[i])) {
      if (!too_large) exponent = exponent * 10 + (s[i] - '0');
      too_large = too_large || exponent > kMaxDbcScale;
      ++i;
    }
    if (i != s.size()) return not_a_number();
    if (too_large)
      return refuse("has an exponent beyond -" + std::to_string(kMaxDbcScale) + ".." +
                    std::to_string(kMaxDbcScale));
    if (exp_negative) exponent = -exponent;
  }
  if (i != s.size()) return not_a_number();
  long scale = frac - exponent;
  if (scale > kMaxDbcScale)
    return refuse("needs " + std::to_string(scale) + " decimals; a DBC number may have at most " +
                  std::to_string(kMaxDbcScale));
  const size_t first = digits.find_first_not_of('0');
  DbcNumber n;
  n.mantissa = first == std::string::npos ? mpz_class(0) : mpz_class(digits.substr(first), 10);
  if (scale < 0) {  // 1e3: fold the exponent into the mantissa
    n.mantissa *= pow10(static_cast<int>(-scale));
    scale = 0;
  }
  n.scale = static_cast<int>(scale);
  if (negative) n.mantissa = -n.mantissa;
  return n;
}

std::optional<mpz_class> parse_dbc_integer(std::string_view s) {
  size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  if (i == s.size() || s.size() - i > kMaxDbcIntegerDigits) return std::nullopt;
  for (size_t k = i; k < s.size(); ++k)
    if (!is_digit(s[k])) return std::nullopt;
  mpz_class v(std::string(s.substr(i)), 10);
  if (negative) v = -v;
  return v;
}

mpz_class mantissa_at(const DbcNumber& n, int scale) {
  return scale == n.scale ? n.mantissa : mpz_class(n.mantissa * pow10(scale - n.scale));
}

bool less(const DbcNumber& a, const DbcNumber& b) {
  const int scale = a.scale > b.scale ? a.scale : b.scale;
  return mantissa_at(a, scale) < mantissa_at(b, scale);
}

bool is_one(const DbcNumber& n) { return n.mantissa == mantissa_at(DbcNumber{1, 0}, n.scale); }
bool is_zero(const DbcNumber& n) { return n.mantissa == 0; }

}  // namespace kingpin::host
