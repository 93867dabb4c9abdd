// view::gnuplot_string, the one route by which text reaches a gnuplot
// script: checked against gnuplot itself, which must read every string
// back byte for byte (its `print` writes the string it parsed), and by the
// shape of what it writes (nothing that could end the string or reach
// gnuplot's command line).
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "common/scratch_dir.hpp"
#include "view/gnuplot_figure.hpp"

#include "CppUTest/TestHarness.h"

using kingpin::host::ScratchDir;
using kingpin::host::view::gnuplot_string;

namespace {

// What gnuplot prints for `print LITERAL` (print writes to standard error).
std::string gnuplot_prints(const std::string& literal) {
  ScratchDir dir;
  const std::string script = dir.file("print.gp");
  const std::string printed = dir.file("printed.txt");
  std::ofstream(script) << "set print " << gnuplot_string(printed) << "\nprint " << literal << "\n";
  std::string program = "gnuplot";
  std::string argument = script;
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  int status = 0;
  if (posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, environ) != 0)
    FAIL("cannot start gnuplot");
  waitpid(pid, &status, 0);
  CHECK_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::ifstream in(printed, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string every_byte() {
  std::string s;
  for (int c = 1; c < 256; ++c) s += static_cast<char>(c);
  return s;
}

}  // namespace

TEST_GROUP(GnuplotString){};

TEST(GnuplotString, GnuplotReadsEveryByteBack) {
  const std::string s = every_byte();
  STRCMP_EQUAL((s + "\n").c_str(), gnuplot_prints(gnuplot_string(s)).c_str());
  CHECK_EQUAL(s.size() + 1, gnuplot_prints(gnuplot_string(s)).size());
}

TEST(GnuplotString, AnInjectionAttemptIsText) {
  ScratchDir dir;
  const std::string marker = dir.file("PWNED");
  const std::string attack = "c'\"\nsystem \"touch " + marker + "\"\n#`touch " + marker + "` @x\r";
  STRCMP_EQUAL((attack + "\n").c_str(), gnuplot_prints(gnuplot_string(attack)).c_str());
  CHECK_TRUE(access(marker.c_str(), F_OK) != 0);
}

TEST(GnuplotString, WritesOnlyPlainCharactersBetweenItsQuotes) {
  const std::string q = gnuplot_string(every_byte());
  CHECK_EQUAL('"', q.front());
  CHECK_EQUAL('"', q.back());
  for (size_t i = 1; i + 1 < q.size(); ++i) {
    const char c = q[i];
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       std::string(" .,:/-_+=()%\\").find(c) != std::string::npos;
    CHECK_TRUE_TEXT(plain, ("byte " + std::to_string(static_cast<unsigned char>(c)) + " at " +
                            std::to_string(i) + " stands for itself")
                               .c_str());
  }
}

TEST(GnuplotString, EscapesAreThreeOctalDigits) {
  // A digit after an escape must not join it: "\0011" is byte 1 then '1'.
  STRCMP_EQUAL("\"\\0011\"", gnuplot_string(std::string("\x01") + "1").c_str());
  STRCMP_EQUAL("\"a\\047b\"", gnuplot_string("a'b").c_str());
  STRCMP_EQUAL("\"\\012\"", gnuplot_string("\n").c_str());
}
