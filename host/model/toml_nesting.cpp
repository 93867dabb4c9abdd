#include "model/toml_nesting.hpp"

#include "common/printable.hpp"

namespace kingpin::host {
namespace {

constexpr size_t kStartMax = 40;  // characters of a chain's start quoted

bool is_word_char(char c) {
  switch (c) {
    case ' ':
    case '\t':
    case '\r':
    case '\n':
    case '.':
    case '"':
    case '\'':
    case '#':
    case '=':
    case ',':
    case '[':
    case ']':
    case '{':
    case '}':
      return false;
    default:
      return true;
  }
}

class Scanner {
 public:
  Scanner(std::string_view text, int max_parts, int max_depth)
      : s_(text), max_parts_(max_parts), max_depth_(max_depth) {}

  std::optional<TomlNesting> run() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        ++line_;
        ++i_;
        end_chain();
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++i_;  // whitespace may surround a key's dots
      } else if (c == '#') {
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
        end_chain();
      } else if (c == '"' || c == '\'') {
        if (starts(c, 3)) {
          multi_line_string(c);
          end_chain();  // a multi-line string is never part of a key
        } else {
          const size_t begin = i_;
          single_line_string(c);
          if (word(begin)) return problem_;
        }
      } else if (c == '.') {
        if (!in_chain_) begin_chain(i_, 0);
        after_dot_ = true;
        ++i_;
      } else if (c == '[' || c == '{') {
        end_chain();
        ++i_;
        if (++depth_ > max_depth_)
          return TomlNesting{TomlNesting::Kind::brackets, line_, depth_, ""};
      } else if (c == ']' || c == '}') {
        end_chain();
        ++i_;
        if (depth_ > 0) --depth_;
      } else if (c == '=' || c == ',') {
        end_chain();
        ++i_;
      } else {
        const size_t begin = i_;
        while (i_ < s_.size() && is_word_char(s_[i_])) ++i_;
        if (word(begin)) return problem_;
      }
    }
    return std::nullopt;
  }

 private:
  bool starts(char q, size_t n) const {
    if (s_.size() - i_ < n) return false;
    for (size_t k = 0; k < n; ++k)
      if (s_[i_ + k] != q) return false;
    return true;
  }

  // From an opening quote to past its closing one (or the line's end: an
  // unterminated string, which toml++ refuses there).
  void single_line_string(char q) {
    ++i_;
    while (i_ < s_.size() && s_[i_] != '\n') {
      if (q == '"' && s_[i_] == '\\' && i_ + 1 < s_.size() && s_[i_ + 1] != '\n') {
        i_ += 2;
      } else if (s_[i_++] == q) {
        return;
      }
    }
  }

  // From """ or ''' to past the closing delimiter, which may carry up to
  // two quotes of the content ("""a"""" is the string a").
  void multi_line_string(char q) {
    i_ += 3;
    while (i_ < s_.size()) {
      if (s_[i_] == '\n') ++line_;
      if (q == '"' && s_[i_] == '\\' && i_ + 1 < s_.size()) {
        if (s_[i_ + 1] == '\n') ++line_;
        i_ += 2;
      } else if (starts(q, 3)) {
        i_ += 3;
        for (int extra = 0; extra < 2 && i_ < s_.size() && s_[i_] == q; ++extra) ++i_;
        return;
      } else {
        ++i_;
      }
    }
  }

  void begin_chain(size_t at, long parts) {
    in_chain_ = true;
    chain_begin_ = at;
    chain_line_ = line_;
    parts_ = parts;
  }

  void end_chain() {
    in_chain_ = false;
    after_dot_ = false;
  }

  // A word or quoted key part from `begin`: true when it makes its chain
  // too long (problem_ then says so).
  bool word(size_t begin) {
    if (in_chain_ && after_dot_) {
      ++parts_;
    } else {
      begin_chain(begin, 1);
    }
    after_dot_ = false;
    if (parts_ <= max_parts_) return false;
    // printable() cuts at 40 and adds "..."; a shorter start gets it too:
    // the chain goes on.
    const std::string_view chain = s_.substr(chain_begin_, i_ - chain_begin_);
    const std::string start = printable(chain, kStartMax) + (chain.size() > kStartMax ? "" : "...");
    problem_ = TomlNesting{TomlNesting::Kind::key_parts, chain_line_, parts_, start};
    // Count the whole chain for the message (it stays linear: one pass).
    for (;;) {
      while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
      if (i_ >= s_.size() || s_[i_] != '.') break;
      ++i_;
      while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
      if (i_ < s_.size() && (s_[i_] == '"' || s_[i_] == '\'')) {
        single_line_string(s_[i_]);
      } else {
        while (i_ < s_.size() && is_word_char(s_[i_])) ++i_;
      }
      ++problem_.count;
    }
    return true;
  }

  std::string_view s_;
  int max_parts_;
  int max_depth_;
  size_t i_ = 0;
  int line_ = 1;
  int depth_ = 0;
  bool in_chain_ = false;
  bool after_dot_ = false;
  size_t chain_begin_ = 0;
  int chain_line_ = 1;
  long parts_ = 0;
  TomlNesting problem_{TomlNesting::Kind::key_parts, 0, 0, ""};
};

}  // namespace

std::optional<TomlNesting> find_deep_toml_nesting(std::string_view text, int max_parts,
                                                  int max_depth) {
  return Scanner(text, max_parts, max_depth).run();
}

}  // namespace kingpin::host
