// BO_ and SG_: messages and their signals.
#include <cstdlib>

#include "canlog/dbc_build.hpp"
#include "canlog/digits.hpp"
#include "common/printable.hpp"

namespace kingpin::host {
namespace {

constexpr uint32_t kExtendedFlag = 0x80000000u;
// Vector's pseudo-message holding signals that belong to no message; some
// tools write it with bit 31 set, some without.
constexpr uint32_t kIndependentSignals = 0xC0000000u;
constexpr uint32_t kIndependentSignalsPlain = 0x40000000u;
constexpr int kMaxBytes = 64;  // CAN FD

// A small unsigned decimal (start bit, length, DLC), at most `max`.
int read_small(StatementCursor& c, const char* what, int max) {
  const int line = c.line();
  const std::string_view w = c.word(what);
  if (!all_digits(w) || w.size() > 4 || std::atoi(std::string(w).c_str()) > max)
    throw StatementError{line, std::string(what) + " '" + printable(w) + "' (0.." + std::to_string(max) + ")"};
  return std::atoi(std::string(w).c_str());
}

// "M", "m3", "m3M"; false for anything else.
bool parse_mux(std::string_view w, DbcSignal& s) {
  if (w == "M") {
    s.is_multiplexor = true;
    return true;
  }
  if (w.size() < 2 || w[0] != 'm') return false;
  std::string_view digits = w.substr(1);
  if (digits.back() == 'M') {
    s.is_multiplexor = true;
    digits.remove_suffix(1);
  }
  if (!all_digits(digits) || digits.size() > 19) return false;
  s.mux_value = std::strtoull(std::string(digits).c_str(), nullptr, 10);
  return true;
}

DbcNumber read_number(StatementCursor& c, const char* what, std::string& text, double& value) {
  const int line = c.line();
  text = std::string(c.word(what));
  std::string why;
  const std::optional<DbcNumber> n = parse_dbc_number(text, &why);
  if (!n) throw StatementError{line, std::string(what) + " '" + printable(text) + "' " + why};
  value = std::strtod(text.c_str(), nullptr);
  return *n;
}

}  // namespace

bool is_dbc_identifier(std::string_view name) {
  const auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; };
  if (name.empty() || !letter(name[0])) return false;
  for (char c : name)
    if (!letter(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

uint32_t read_raw_id(StatementCursor& c) {
  const int line = c.line();
  const std::string_view w = c.word("a message ID");
  if (!all_digits(w) || w.size() > 10 || std::strtoull(std::string(w).c_str(), nullptr, 10) > 0xFFFFFFFFull)
    throw StatementError{line, "message ID '" + printable(w) + "' is not a 32-bit decimal number"};
  return static_cast<uint32_t>(std::strtoull(std::string(w).c_str(), nullptr, 10));
}

void read_message(DbcBuild& b, const DbcStatement& s) {
  b.current = -1;
  b.skip_signals = false;
  StatementCursor c(s);
  uint32_t raw_id = 0;
  DbcMessage m;
  try {
    raw_id = read_raw_id(c);
    m.name = std::string(c.word("the message name"));
    c.punct(':', "after the message name");
    m.dlc = read_small(c, "message length", 9999);
  } catch (const StatementError& e) {
    b.skip_signals = true;  // its signals cannot be placed: skip them
    b.warn(e.line, "cannot read the message (" + e.what + "); it and its signals are skipped");
    return;
  }
  if (raw_id == kIndependentSignals || raw_id == kIndependentSignalsPlain) {
    b.skip_signals = true;
    return;
  }
  m.extended = (raw_id & kExtendedFlag) != 0;
  m.id = raw_id & ~kExtendedFlag;
  m.line = s.line;
  const bool valid_id = m.extended ? m.id <= 0x1FFFFFFFu : m.id <= 0x7FFu;
  b.dbc.messages.push_back(m);
  b.problem_line.push_back(0);
  b.signals_by_name.emplace_back();
  const size_t index = b.dbc.messages.size() - 1;
  DbcMessage& added = b.dbc.messages.back();
  if (!is_dbc_identifier(added.name)) b.problem(added, s.line, std::string("its name is ") + kIdentifierRule);
  if (!valid_id)
    b.problem(added, s.line, "identifier " + std::to_string(raw_id) + " is not an 11-bit or 29-bit CAN ID");
  if (added.dlc > kMaxBytes) b.problem(added, s.line, std::to_string(added.dlc) + " bytes, more than CAN FD's 64");
  const auto same_id = b.by_raw_id.find(raw_id);
  if (same_id != b.by_raw_id.end()) {
    DbcMessage& first = b.dbc.messages[same_id->second];
    const std::string why = "identifier " + std::to_string(raw_id) + " is defined twice (lines " +
                            std::to_string(first.line) + " and " + std::to_string(s.line) + ")";
    b.problem(first, s.line, why);
    b.problem(added, s.line, why);
  } else {
    b.by_raw_id[raw_id] = index;
  }
  if (!b.by_name.emplace(added.name, index).second)
    b.problem(added, s.line, "the name is also used by the message of line " +
                                 std::to_string(b.dbc.messages[b.by_name[added.name]].line));
  b.current = static_cast<int>(index);
}

void read_signal(DbcBuild& b, const DbcStatement& s) {
  if (b.skip_signals) return;
  if (b.current < 0) {
    b.warn(s.line, "SG_ outside a BO_ message; skipped");
    return;
  }
  DbcMessage& m = b.dbc.messages[static_cast<size_t>(b.current)];
  StatementCursor c(s);
  DbcSignal sig;
  sig.line = s.line;
  DbcNumber min, max;  // [min|max]: checked, not used to decode
  std::string min_text, max_text;
  double unused = 0;
  try {
    sig.name = std::string(c.word("the signal name"));
    if (c.next_is_word() && !parse_mux(c.word("a multiplexer indicator"), sig))
      throw StatementError{s.line, "multiplexer indicator: expected M, mN or mNM"};
    c.punct(':', "after the signal name");
    sig.start = read_small(c, "start bit", kMaxBytes * 8 - 1);
    c.punct('|', "between start bit and length");
    sig.length = read_small(c, "length", 64);
    if (sig.length < 1) throw StatementError{s.line, "length 0 (1..64)"};
    c.punct('@', "before the byte order");
    // "1+" is one word; "1 +" two.
    std::string order(c.word("the byte order and sign, e.g. 1+"));
    if (order.size() == 1 && c.next_is_word()) order += std::string(c.word("the sign"));
    if (order.size() != 2 || (order[0] != '0' && order[0] != '1') || (order[1] != '+' && order[1] != '-'))
      throw StatementError{s.line, "byte order and sign '" + printable(order) + "': expected 1+, 1-, 0+ or 0-"};
    sig.intel = order[0] == '1';
    sig.is_signed = order[1] == '-';
    c.punct('(', "before the factor");
    sig.factor = read_number(c, "factor", sig.factor_text, sig.factor_value);
    c.punct(',', "between factor and offset");
    sig.offset = read_number(c, "offset", sig.offset_text, sig.offset_value);
    c.punct(')', "after the offset");
    c.punct('[', "before the range");
    min = read_number(c, "minimum", min_text, unused);
    c.punct('|', "in the range");
    max = read_number(c, "maximum", max_text, unused);
    c.punct(']', "after the range");
    sig.unit = c.string("the unit");
  } catch (const StatementError& e) {
    b.problem(m, e.line, "signal " + (sig.name.empty() ? std::string("?") : printable(sig.name)) +
                             ": cannot read it (" + e.what + ")");
    return;
  }
  // canmatrix and cantools accept a range upside down: a warning, no more.
  if (less(max, min))
    b.warn(s.line, "signal " + printable(sig.name) + " of message " + printable(m.name) + ": minimum " +
                       printable(min_text) + " is above maximum " + printable(max_text) + "; decoded all the same");
  if (!is_dbc_identifier(sig.name)) {
    b.problem(m, s.line, "signal " + printable(sig.name) + ": the name is " + kIdentifierRule);
    return;
  }
  if (!b.add_signal(m, std::move(sig))) b.problem(m, s.line, "signal " + printable(sig.name) + " is defined twice");
}

}  // namespace kingpin::host
