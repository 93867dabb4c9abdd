// SysTick on the processor clock (CLKSOURCE = 1) as a 64-bit tick counter.
#include "board.hpp"

namespace {

volatile uint32_t& reg(uint32_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }
constexpr uint32_t kSysTickCtrl = 0xE000E010;  // CSR: ENABLE, TICKINT, CLKSOURCE
constexpr uint32_t kSysTickReload = 0xE000E014;
constexpr uint32_t kSysTickCurrent = 0xE000E018;
constexpr uint32_t kPeriod = 1u << 24;  // the counter's full 24-bit range

volatile uint32_t g_wraps = 0;

}  // namespace

extern "C" void systick_handler() { g_wraps = g_wraps + 1; }

namespace kingpin::board {

void start_ticks() {
  reg(kSysTickCtrl) = 0;
  reg(kSysTickReload) = kPeriod - 1;
  reg(kSysTickCurrent) = 0;  // any write clears it: it reloads on the next tick
  g_wraps = 0;
  reg(kSysTickCtrl) = 0x7;  // processor clock, wrap interrupt, enabled
  // The cleared counter reads 0 until the first tick reloads it: wait for
  // that (one tick), or the first reading would be a whole period ahead.
  while (reg(kSysTickCurrent) == 0) {
  }
}

uint64_t ticks() {
  // Re-read when a wrap interrupt landed between the two halves.
  for (;;) {
    const uint32_t wraps = g_wraps;
    const uint32_t current = reg(kSysTickCurrent);
    if (wraps == g_wraps) return uint64_t{wraps} * kPeriod + (kPeriod - 1 - current);
  }
}

}  // namespace kingpin::board
