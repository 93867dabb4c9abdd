// The golden run on the mps2-an385 board, printed through semihosting.
#include <string.h>

#include "board.hpp"
#include "golden.hpp"

void golden::print_line(const char* text) {
  kingpin::board::write_stdout(text, strlen(text));
  kingpin::board::write_stdout("\n", 1);
}

int kingpin::board::image_main() { return golden::run(); }
