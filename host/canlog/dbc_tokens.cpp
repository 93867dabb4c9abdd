#include "canlog/dbc_tokens.hpp"

#include "common/input_error.hpp"

namespace kingpin::host {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}
bool is_punct(char c) {
  return c == ':' || c == '|' || c == '@' || c == '(' || c == ')' || c == '[' || c == ']' ||
         c == ',' || c == ';';
}

}  // namespace

std::vector<DbcToken> tokenize_dbc(std::string_view text, const std::string& name) {
  std::vector<DbcToken> out;
  size_t i = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;  // a UTF-8 byte-order mark
  int line = 1;
  int last_line = 0;  // the line of the last token's start
  const size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      continue;
    }
    if (is_space(c)) {
      ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    DbcToken t;
    t.line = line;
    t.line_start = line != last_line;
    last_line = line;
    if (c == '"') {
      const size_t from = ++i;
      while (i < n && text[i] != '"') {
        if (text[i] == '\\' && i + 1 < n && text[i + 1] != '\n') ++i;
        if (text[i] == '\n') ++line;
        ++i;
      }
      if (i >= n)
        throw InputError(name + ":" + std::to_string(t.line) +
                         ": unterminated string: a '\"' without its closing quote");
      t.kind = TokenKind::string;
      t.text = text.substr(from, i - from);
      ++i;
      // A string over several lines: the next token on its last line is
      // not the first on that line.
      last_line = line;
    } else if (is_punct(c)) {
      t.kind = TokenKind::punct;
      t.text = text.substr(i, 1);
      ++i;
    } else {
      const size_t from = i;
      while (i < n && !is_space(text[i]) && !is_punct(text[i]) && text[i] != '"') ++i;
      t.kind = TokenKind::word;
      t.text = text.substr(from, i - from);
    }
    out.push_back(t);
  }
  return out;
}

std::string unescape_dbc_string(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size() && (text[i + 1] == '"' || text[i + 1] == '\\')) ++i;
    out += text[i];
  }
  return out;
}

}  // namespace kingpin::host
