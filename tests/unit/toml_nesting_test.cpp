// The pre-parse guard against toml++'s unbounded recursion: dotted keys and
// headers are measured by their parts, brackets by their depth; comments
// and strings (whose dots and brackets are text) are skipped as TOML
// defines them. Expected counts are the inputs' own, by construction.
#include <optional>
#include <string>

#include "model/toml_nesting.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::find_deep_toml_nesting;
using kingpin::host::TomlNesting;

namespace {

std::string repeat(const std::string& s, int n, const std::string& sep) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? sep : "") + s;
  return out;
}

std::optional<TomlNesting> scan(const std::string& text) {
  return find_deep_toml_nesting(text, 3, 2);
}

}  // namespace

TEST_GROUP(TomlNesting){};

TEST(TomlNesting, AcceptsAGeometryFile) {
  const std::string text =
      "# a corner\n[hardpoints]\nupper_front = [-330.5, 290, 1e2] # mm\n"
      "[wheel]\nstatic_camber = -1.0\n\"quoted\".key = 'x.y.z.w'\n"
      "a.b.c = { d = 1.5, e = [1, 2] }\n";
  CHECK_FALSE(scan(text).has_value());
}

TEST(TomlNesting, CountsEveryPartOfADottedKey) {
  const auto n = scan("ok = 1\n\na.b . c.d = 1\n");
  CHECK(n.has_value());
  CHECK(n->kind == TomlNesting::Kind::key_parts);
  LONGS_EQUAL(3, n->line);
  LONGS_EQUAL(4, n->count);
  STRCMP_EQUAL("a.b . c.d...", n->start.c_str());
}

TEST(TomlNesting, CountsHeadersAndQuotedParts) {
  const auto h = scan("[" + repeat("a", 40000, ".") + "]\n");
  CHECK(h.has_value());
  LONGS_EQUAL(40000, h->count);
  STRCMP_EQUAL("a.a.a.a...", h->start.c_str());  // up to the first part past the limit
  const auto q = scan(repeat("\"a.b\"", 5, ".") + " = 1\n");
  CHECK(q.has_value());
  LONGS_EQUAL(5, q->count);
}

// The start is quoted as every reader quotes a file's text (printable()):
// at most 40 characters, a byte outside printable ASCII as \xNN, so a cut
// never splits a UTF-8 character nor lets a tab through.
TEST(TomlNesting, QuotesTheStartPrintableAndCut) {
  const auto u = scan(repeat("\"\xC3\xA9\t\"", 4, ".") + " = 1\n");
  CHECK(u.has_value());
  STRCMP_EQUAL("\"\\xC3\\xA9\\x09\".\"\\xC3\\xA9\\x09\".\"\\xC3\\xA9\\x09\".\"\\xC3\\xA9\\x09\"...",
               u->start.c_str());
  const auto w = scan(repeat(std::string(100, 'w'), 4, ".") + " = 1\n");
  CHECK(w.has_value());
  STRCMP_EQUAL((std::string(40, 'w') + "...").c_str(), w->start.c_str());
}

TEST(TomlNesting, CountsKeysInsideInlineTables) {
  const auto n = scan("x = { y = 1, a.a.a.a = 2 }\n");
  CHECK(n.has_value());
  LONGS_EQUAL(4, n->count);
}

TEST(TomlNesting, MeasuresBracketDepth) {
  const auto n = scan("\nx = [[[1]]]\n");
  CHECK(n.has_value());
  CHECK(n->kind == TomlNesting::Kind::brackets);
  LONGS_EQUAL(2, n->line);
  LONGS_EQUAL(3, n->count);
  CHECK_FALSE(scan("x = [[1], [2]]\ny = {a = {b = 1}}\n").has_value());
}

TEST(TomlNesting, SkipsCommentsAndStrings) {
  const std::string dots = repeat("a", 50, ".");
  CHECK_FALSE(scan("# " + dots + " [[[[[\n").has_value());
  CHECK_FALSE(scan("x = \"" + dots + "[[[[\"\n").has_value());
  CHECK_FALSE(scan("x = '" + dots + "'\n").has_value());
  CHECK_FALSE(scan("x = \"\\\"" + dots + "\"\n").has_value());  // an escaped quote stays inside
  CHECK_FALSE(scan("x = \"\"\"\n" + dots + "\n\"\"\"\n").has_value());
  CHECK_FALSE(scan("x = '''" + dots + "'''\n").has_value());
}

TEST(TomlNesting, MultiLineStringsEndAsTomlEndsThem) {
  // """a"""" is the string a" (up to two quotes before the delimiter):
  // what follows is a key, not the start of another string.
  const auto n = scan("x = { y = \"\"\"a\"\"\"\", a.a.a.a = 1 }\n");
  CHECK(n.has_value());
  LONGS_EQUAL(4, n->count);
  // Lines inside a multi-line string are counted.
  const auto m = scan("x = '''\n\n'''\na.a.a.a = 1\n");
  CHECK(m.has_value());
  LONGS_EQUAL(4, m->line);
}
