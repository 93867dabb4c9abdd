// The mps2-an385 board as kingpin's bare-metal images use it under QEMU:
// console and files through ARM semihosting (newlib's librdimon), a
// processor-clock tick counter, and stack measurement. Each image defines
// kingpin::board::image_main(); the reset handler runs it and exits with its
// status through semihosting (C++ forbids calling main() itself).
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace kingpin::board {

int image_main();  // defined by each image

// The processor clock of the AN385 FPGA image. Under QEMU with
// `-icount shift=0` one instruction takes one virtual nanosecond, so one
// tick of this clock is kInstructionsPerTick instructions exactly.
constexpr uint32_t kCpuHz = 25000000;
constexpr uint32_t kInstructionsPerTick = 1000000000u / kCpuHz;  // 40

// Writes to the host's standard output or standard error; the _line forms
// write a C string and a newline.
void write_stdout(const char* text, size_t length);
void write_stderr(const char* text, size_t length);
void write_stdout_line(const char* text);
void write_stderr_line(const char* text);

// Files on the host, relative to QEMU's working directory: create (or
// truncate) one, append to it, close it. -1 / false when the host refuses.
int file_create(const char* name);
bool file_write(int file, const uint8_t* bytes, size_t length);
bool file_close(int file);

// Processor-clock ticks since start_ticks(): SysTick's 24-bit down-counter
// extended to 64 bits by its wrap interrupt.
void start_ticks();
uint64_t ticks();

// Stack high-water measurement: paint_stack() fills the unused stack below
// the caller's frame with a pattern; stack_used() returns how far below the
// caller's stack pointer at that time the stack has since reached (the
// deepest call made after painting, the caller's own frame excluded).
void paint_stack();
size_t stack_used();
size_t stack_size();

}  // namespace kingpin::board
