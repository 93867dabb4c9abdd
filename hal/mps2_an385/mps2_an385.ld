/* QEMU's mps2-an385 (ARM MPS2 FPGA image AN385: a Cortex-M3, no FPU).
 * Code in ZBT SSRAM1 at 0 (read-only here: flash on a real part), data in
 * ZBT SSRAM2/3 at 0x20000000. -kernel loads the ELF's sections where they
 * are linked; the reset handler copies .data from its load address.
 * No heap: nothing may call malloc or sbrk (the link wraps them into
 * undefined symbols, see board CMake), so there is no heap region either. */
MEMORY {
  CODE (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(reset_handler)

STACK_SIZE = 16K;

SECTIONS {
  .text : {
    KEEP(*(.vectors))
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
  } > CODE
  .init_array : {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE
  .ARM.exidx : { *(.ARM.exidx*) } > CODE

  .data : {
    __data_start = .;
    *(.data*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > CODE
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : {
    __bss_start = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  /* rdimon's _sbrk (linked with its write()) names `end`; it is never
   * called, so the heap it would start is empty. */
  end = __bss_end;

  .stack (NOLOAD) : {
    __stack_limit = .;
    . += STACK_SIZE;
    __stack_top = .;
  } > RAM
}
