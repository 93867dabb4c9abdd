// Stack high-water mark by painting: every word of the stack below the
// current frame is filled with a pattern, and the deepest word no longer
// holding it marks how far the stack grew.
#include "board.hpp"

extern "C" uint32_t __stack_limit, __stack_top;

namespace kingpin::board {
namespace {

constexpr uint32_t kPaint = 0x5AA5C33Cu;
constexpr size_t kMargin = 64;  // bytes left unpainted below our own frame
uintptr_t g_mark = 0;           // the caller's stack pointer at paint time

}  // namespace

void paint_stack() {
  uintptr_t sp = 0;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  g_mark = sp;
  uint32_t* const end = reinterpret_cast<uint32_t*>(sp - kMargin);
  for (uint32_t* p = &__stack_limit; p < end; ++p) *p = kPaint;
}

size_t stack_used() {
  const uint32_t* p = &__stack_limit;
  while (p < &__stack_top && *p == kPaint) ++p;
  const uintptr_t deepest = reinterpret_cast<uintptr_t>(p);
  return deepest < g_mark ? static_cast<size_t>(g_mark - deepest) : 0;
}

size_t stack_size() {
  return static_cast<size_t>(reinterpret_cast<uintptr_t>(&__stack_top) -
                             reinterpret_cast<uintptr_t>(&__stack_limit));
}

}  // namespace kingpin::board
