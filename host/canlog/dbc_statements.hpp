// DBC statements from tokens: a keyword and the tokens after it. BO_, SG_,
// BU_, BS_, VERSION and NS_ end with their line (NS_ takes the indented
// keyword list below it, BU_ the lines of node names below it); the others (CM_, BA_, VAL_, ...)
// end at ';', or, should the ';' be missing, before the next line that starts with a keyword. A
// line starting with an unknown word is skipped up to the next keyword. Blank lines and // comments
// are not statements, so they do not end a message's signal list. The readers walk a statement with
// a StatementCursor, which throws StatementError for what it did not expect.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "canlog/dbc_tokens.hpp"

namespace kingpin::host {

struct DbcStatement {
  std::string_view keyword;  // "BO_", "SG_", ... (an unknown word for skipped lines)
  bool known = false;
  const DbcToken* begin = nullptr;  // the tokens after the keyword,
  const DbcToken* end = nullptr;    // without the closing ';'
  int line = 0;                     // of the keyword
  bool terminated = true;           // false: a ';' statement without its ';'
};

std::vector<DbcStatement> split_statements(const std::vector<DbcToken>& tokens);

struct StatementError {
  int line;
  std::string what;
};

class StatementCursor {
 public:
  explicit StatementCursor(const DbcStatement& s) : s_(s), at_(s.begin) {}
  bool done() const { return at_ == s_.end; }
  const DbcToken& peek() const;  // throws when done
  bool next_is(char punct) const { return !done() && at_->is(punct); }
  bool next_is_word() const { return !done() && at_->kind == TokenKind::word; }
  std::string_view word(const char* what);  // a word token, or throws "expected WHAT"
  std::string string(const char* what);     // a string token, unescaped
  void punct(char p, const char* what);     // that punctuation, or throws
  bool accept(char p);                      // skips p if it is next
  void skip() { ++at_; }
  int line() const { return done() ? s_.line : at_->line; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  const DbcStatement& s_;
  const DbcToken* at_;
};

}  // namespace kingpin::host
