// The golden run on the mps2-an385 board, printed through semihosting.
#include "board.hpp"
#include "golden.hpp"

void golden::print_line(const char* text) { kingpin::board::write_stdout_line(text); }

int kingpin::board::image_main() { return golden::run(); }
