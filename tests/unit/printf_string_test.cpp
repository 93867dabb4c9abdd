// common/printf_string: the text of a format, however long, never cut.
#include "common/printf_string.hpp"

#include <string>

#include "CppUTest/TestHarness.h"

using kingpin::host::printf_string;

TEST_GROUP(PrintfString){};

TEST(PrintfString, FormatsAsPrintfDoes) {
  STRCMP_EQUAL("travel -12.50 mm, id 0x01F0, 7 turns",
               printf_string("travel %.2f mm, id 0x%04X, %d turns", -12.5, 0x1F0u, 7).c_str());
  STRCMP_EQUAL("", printf_string("%s", "").c_str());
  STRCMP_EQUAL("%41", printf_string("%%%02X", 0x41).c_str());
}

// Longer than any fixed buffer it replaces (256): every byte kept, and
// the length is exactly the arguments' sum.
TEST(PrintfString, KeepsTextOfAnyLength) {
  const std::string long_name(5000, 'x');
  const std::string s = printf_string("%s: %s at %d", long_name.c_str(), long_name.c_str(), 12345);
  LONGS_EQUAL(5000 + 2 + 5000 + 4 + 5, s.size());
  CHECK(s == long_name + ": " + long_name + " at 12345");
}
