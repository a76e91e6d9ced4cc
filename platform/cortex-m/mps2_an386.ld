/* Linker script for the Arm MPS2 board with the AN386 FPGA image
 * (Cortex-M4 with FPU), as qemu-system-arm -M mps2-an386 models it:
 *   0x00000000  ZBT SSRAM1, 4 MiB   code memory; the vector table at 0
 *   0x20000000  ZBT SSRAM2/3, 4 MiB data memory
 *   0x21000000  PSRAM, 16 MiB
 * The firmware is sized for a 128 KiB-RAM microcontroller, not for this
 * board: RAM below is the 128 KiB budget (nasdqn's kMcuRamBudgetBytes) at
 * the start of SSRAM2/3, so the link fails when .data + .bss + the stack
 * reserve outgrow it. PSRAM is for test images only (the full golden
 * scenario needs 1 MiB); product images put nothing there. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
  PSRAM (rw)  : ORIGIN = 0x21000000, LENGTH = 16M
}

/* Stack reserve (nasdqn's kMcuStackReserveBytes); the size test checks the
 * measured worst case against it. */
_stack_reserve = DEFINED(_stack_reserve) ? _stack_reserve : 8K;

ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector ORIGIN(FLASH) :
  {
    KEEP(*(.isr_vector))
  } > FLASH

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  /* Unwind tables libgcc's objects may carry even with -fno-exceptions. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH
  _sidata = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  .psram (NOLOAD) :
  {
    *(.psram .psram.*)
  } > PSRAM

  /* The stack grows down from the top of the RAM budget. */
  _estack = ORIGIN(RAM) + LENGTH(RAM);
  ASSERT(_ebss + _stack_reserve <= _estack,
         "RAM budget exceeded: .data + .bss + stack reserve > 128 KiB")

  /DISCARD/ : { *(.ARM.attributes.discard) }
}
