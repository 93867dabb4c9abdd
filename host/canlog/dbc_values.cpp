// VAL_ (value descriptions), SIG_VALTYPE_ (float and double signals) and
// SG_MUL_VAL_ (extended multiplexing). They name a message and a signal,
// so they are kept until the file is read and applied by finish_dbc.
#include <algorithm>
#include <cstdlib>

#include "canlog/dbc_build.hpp"
#include "canlog/digits.hpp"
#include "common/printable.hpp"

namespace kingpin::host {
namespace {

// "12-15" -> {12, 15}; why not, otherwise.
bool parse_range(const std::string& text, MuxRange& out, std::string& why) {
  const size_t dash = text.find('-');
  std::string lo = dash == std::string::npos ? "" : text.substr(0, dash);
  std::string hi = dash == std::string::npos ? "" : text.substr(dash + 1);
  if (!all_digits(lo) || !all_digits(hi)) {
    why = "expected LOW-HIGH, two decimal numbers";
    return false;
  }
  lo.erase(0, std::min(lo.find_first_not_of('0'), lo.size() - 1));
  hi.erase(0, std::min(hi.find_first_not_of('0'), hi.size() - 1));
  if (lo.size() > 19 || hi.size() > 19) {
    why = "a value of more than 19 digits";
    return false;
  }
  out.low = std::strtoull(lo.c_str(), nullptr, 10);
  out.high = std::strtoull(hi.c_str(), nullptr, 10);
  if (out.low > out.high) why = "LOW is above HIGH";
  return out.low <= out.high;
}

}  // namespace

void read_value_descriptions(DbcBuild& b, const DbcStatement& s) {
  StatementCursor c(s);
  if (!c.next_is_word() || !all_digits(c.peek().text)) return;  // an environment variable's table
  PendingChoices p;
  p.line = s.line;
  p.raw_id = read_raw_id(c);
  p.signal = std::string(c.word("the signal name"));
  while (!c.done()) {
    const int line = c.line();
    const std::string_view w = c.word("a raw value");
    std::optional<mpz_class> v = parse_dbc_integer(w);
    if (!v)
      throw StatementError{line, "value '" + printable(w) + "' of signal " + printable(p.signal) +
                                     " is not an integer of up to " +
                                     std::to_string(kMaxDbcIntegerDigits) + " digits"};
    p.entries.emplace_back(std::move(*v), c.string("the value's description"));
  }
  b.choices.push_back(std::move(p));
}

void read_value_type(DbcBuild& b, const DbcStatement& s) {
  StatementCursor c(s);
  PendingValueType p;
  p.line = s.line;
  p.raw_id = read_raw_id(c);
  p.signal = std::string(c.word("the signal name"));
  c.accept(':');
  const std::string_view type = c.word("the value type (0, 1 or 2)");
  if (type != "0" && type != "1" && type != "2")
    c.fail("value type '" + printable(type) + "': expected 0 (integer), 1 (float) or 2 (double)");
  p.type = type[0] - '0';
  b.value_types.push_back(p);
}

void read_multiplex_values(DbcBuild& b, const DbcStatement& s) {
  StatementCursor c(s);
  PendingMultiplex p;
  p.line = s.line;
  p.raw_id = read_raw_id(c);
  p.signal = std::string(c.word("the signal name"));
  p.multiplexor = std::string(c.word("the multiplexor's name"));
  while (!c.done()) {
    std::string text;  // "3-5", or "3 - 5" in several words
    while (!c.done() && !c.next_is(',')) text += std::string(c.word("a value range lo-hi"));
    MuxRange r;
    std::string why;
    if (!parse_range(text, r, why)) c.fail("value range '" + printable(text) + "': " + why);
    p.ranges.push_back(r);
    c.accept(',');
  }
  if (p.ranges.empty()) c.fail("no value range for " + printable(p.signal));
  b.multiplex.push_back(std::move(p));
}

}  // namespace kingpin::host
