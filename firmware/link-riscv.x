/* RV32I on QEMU's virt machine: code and read-only data in FLASH, data,
   .bss and the stack in RAM (both regions in its DRAM, from memory.x).
   QEMU loads every section where it is linked; the start-up zeroes .bss. */
INCLUDE memory.x
ENTRY(_start)

SECTIONS
{
  .text ORIGIN(FLASH) :
  {
    KEEP(*(.init));
    *(.text .text.*);
  } > FLASH

  .rodata : ALIGN(4)
  {
    *(.srodata .srodata.*);
    *(.rodata .rodata.*);
  } > FLASH

  .data : ALIGN(4)
  {
    *(.sdata .sdata.*);
    *(.data .data.*);
  } > RAM

  .bss (NOLOAD) : ALIGN(4)
  {
    __sbss = .;
    *(.sbss .sbss.*);
    *(.bss .bss.*);
    . = ALIGN(4);
    __ebss = .;
  } > RAM

  __sheap = .;
  _stack_start = ORIGIN(RAM) + LENGTH(RAM);
}
