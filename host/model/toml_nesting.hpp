// A guard run before toml++ parses untrusted text: toml++'s parser and its
// tables' destructors recurse once per part of a dotted key or table header
// (`a.b.c = 1`, `[a.b.c]`), so a key of tens of thousands of parts
// overflows the stack. Its nesting of arrays and inline tables it bounds
// itself (TOML_MAX_NESTED_VALUES), but every level may hold dotted keys, so
// both are measured here.
//
// The scan is lexical and linear: it skips comments and strings (basic,
// literal and multi-line, as TOML defines them) and measures every chain of
// words and single-line strings joined by dots — a dotted key, a header's
// key, or a number such as 1.5 (2 parts) — and the depth of [ and { .
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace kingpin::host {

struct TomlNesting {
  enum class Kind { key_parts, brackets } kind;
  int line;           // 1-based, where the chain or the bracket starts
  long count;         // its parts, or the bracket depth reached
  std::string start;  // the key up to the part past the limit, printable() (at most 40 characters),
                      // and "..."
};

// The first chain of more than `max_parts` parts, or bracket nesting deeper
// than `max_depth`, in `text`; nullopt when there is none.
std::optional<TomlNesting> find_deep_toml_nesting(std::string_view text, int max_parts,
                                                  int max_depth);

}  // namespace kingpin::host
