// The golden run: the same core computations on every platform, printed as
// integers (raw fixed-point values, CRCs, frame bytes). Its output on
// x86-64 and on a Cortex-M3 (under QEMU) must be identical to the byte.
#pragma once

namespace golden {

// Supplied by each platform: write one line (without its newline).
void print_line(const char* text);

// Runs everything and prints it; returns 0.
int run();

}  // namespace golden
