// Reset and exception vectors of the Cortex-M3: the reset handler lays out
// memory (copies .data, zeroes .bss, runs constructors), opens the
// semihosting console and runs the image (board::image_main()); a fault
// prints what it was and exits non-zero, so a crashed image can never pass
// a test.
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include "board.hpp"

extern "C" {
extern uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
void initialise_monitor_handles();  // librdimon
void reset_handler();
void fault_handler();
void systick_handler();  // instruction_clock.cpp
}

extern "C" void reset_handler() {
  const uint32_t* src = &__data_load;
  for (uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  for (void (**init)() = __init_array_start; init < __init_array_end; ++init) (*init)();
  initialise_monitor_handles();
  exit(kingpin::board::image_main());
}

extern "C" void fault_handler() {
  static const char kMessage[] = "fault: the image took a processor exception\n";
  write(2, kMessage, sizeof(kMessage) - 1);
  _exit(70);
}

// Cortex-M exception numbers 0..15: initial stack, reset, NMI, HardFault,
// MemManage, BusFault, UsageFault, 4 reserved, SVCall, DebugMonitor,
// reserved, PendSV, SysTick. No device interrupts are used.
__attribute__((section(".vectors"), used)) void (*const g_vectors[16])() = {
    reinterpret_cast<void (*)()>(&__stack_top),
    reset_handler,
    fault_handler,  // NMI
    fault_handler,  // HardFault
    fault_handler,  // MemManage
    fault_handler,  // BusFault
    fault_handler,  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    fault_handler,  // SVCall: nothing here uses SVC
    fault_handler,  // DebugMonitor
    nullptr,
    fault_handler,  // PendSV
    systick_handler,
};
