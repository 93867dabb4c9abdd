#include "canlog/dbc_statements.hpp"

#include "common/printable.hpp"

namespace kingpin::host {
namespace {

const char* const kLineKeywords[] = {"VERSION", "NS_", "BS_", "BU_", "BO_", "SG_"};
const char* const kSemicolonKeywords[] = {
    "CM_",        "BA_DEF_",       "BA_DEF_DEF_",     "BA_",         "VAL_",
    "VAL_TABLE_", "SIG_VALTYPE_",  "SG_MUL_VAL_",     "BO_TX_BU_",   "SIG_GROUP_",
    "EV_",        "ENVVAR_DATA_",  "SGTYPE_",         "SGTYPE_VAL_", "BA_DEF_SGTYPE_",
    "BA_SGTYPE_", "SIG_TYPE_REF_", "BA_DEF_REL_",     "BA_REL_",     "BA_DEF_DEF_REL_",
    "BU_SG_REL_", "BU_EV_REL_",    "BU_BO_REL_",      "CAT_DEF_",    "CAT_",
    "FILTER",     "EV_DATA_",      "SIGTYPE_VALTYPE_"};

bool in(std::string_view w, const char* const* list, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (w == list[i]) return true;
  return false;
}

bool line_keyword(std::string_view w) { return in(w, kLineKeywords, std::size(kLineKeywords)); }
bool semicolon_keyword(std::string_view w) {
  return in(w, kSemicolonKeywords, std::size(kSemicolonKeywords));
}

bool keyword_line(const DbcToken& t) {
  return t.line_start && t.kind == TokenKind::word &&
         (line_keyword(t.text) || semicolon_keyword(t.text));
}

}  // namespace

std::vector<DbcStatement> split_statements(const std::vector<DbcToken>& tokens) {
  std::vector<DbcStatement> out;
  const DbcToken* t = tokens.data();
  const DbcToken* const end = t + tokens.size();
  while (t != end) {
    DbcStatement s;
    s.keyword = t->text;
    s.line = t->line;
    s.known = t->kind == TokenKind::word && (line_keyword(t->text) || semicolon_keyword(t->text));
    ++t;
    s.begin = t;
    if (!s.known) {
      // Not a statement we know: skip to the next line starting with one.
      while (t != end && !keyword_line(*t)) ++t;
      s.end = t;
    } else if (s.keyword == "NS_") {
      // "NS_ :" then one keyword per line, up to the first line with more.
      while (t != end && !t->line_start) ++t;
      while (t != end && t->kind == TokenKind::word && (t + 1 == end || (t + 1)->line_start)) ++t;
      s.end = t;
    } else if (s.keyword == "BU_") {
      // "BU_: A B C", and then maybe more node names on lines of their own
      // ("BU_:" then one per line, as opendbc's tesla_can.dbc has them), up
      // to the first line that starts with a keyword or holds anything else.
      while (t != end && !t->line_start) ++t;
      while (t != end && !keyword_line(*t)) {
        const DbcToken* line_end = t + 1;
        while (line_end != end && !line_end->line_start) ++line_end;
        bool names = true;
        for (const DbcToken* n = t; n != line_end; ++n) names = names && n->kind == TokenKind::word;
        if (!names) break;
        t = line_end;
      }
      s.end = t;
    } else if (line_keyword(s.keyword)) {
      while (t != end && !t->line_start) ++t;
      s.end = t;
    } else {
      while (t != end && !t->is(';') && !keyword_line(*t)) ++t;
      s.end = t;
      s.terminated = t != end && t->is(';');
      if (s.terminated) ++t;
    }
    out.push_back(s);
  }
  return out;
}

const DbcToken& StatementCursor::peek() const {
  if (done()) fail("unexpected end of the statement");
  return *at_;
}

std::string_view StatementCursor::word(const char* what) {
  if (done() || at_->kind != TokenKind::word) fail(std::string("expected ") + what);
  return (at_++)->text;
}

std::string StatementCursor::string(const char* what) {
  if (done() || at_->kind != TokenKind::string)
    fail(std::string("expected ") + what + " in quotes");
  return unescape_dbc_string((at_++)->text);
}

void StatementCursor::punct(char p, const char* what) {
  if (done() || !at_->is(p)) fail(std::string("expected '") + p + "' " + what);
  ++at_;
}

bool StatementCursor::accept(char p) {
  if (done() || !at_->is(p)) return false;
  ++at_;
  return true;
}

void StatementCursor::fail(const std::string& what) const {
  std::string got;
  if (!done()) {
    got = ", got ";
    got += at_->kind == TokenKind::string ? "a string" : "'" + printable(at_->text) + "'";
  }
  throw StatementError{line(), what + got};
}

}  // namespace kingpin::host
