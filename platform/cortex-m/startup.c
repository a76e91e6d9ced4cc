/* Minimal Cortex-M4F startup for the MPS2 AN386 (and any ARMv7E-M part):
 * the vector table, then Reset_Handler enables the FPU, copies .data from
 * flash, zeroes .bss, runs static constructors and calls main().
 *
 * Linker-script symbols (mps2_an386.ld): _estack (initial stack pointer, top
 * of the RAM budget), _sidata (load address of .data), _sdata/_edata, _sbss/_ebss,
 * __init_array_start/__init_array_end. */
#include <stdint.h>

#include "port.h"
#include "startup.h"

/* Declared as a function so that the vector table needs no cast from an
 * object pointer; the linker script defines it as a plain address (no Thumb
 * bit is added to a symbol without a type). */
extern void _estack(void);
extern uint32_t _sidata[];
extern uint32_t _sdata[];
extern uint32_t _edata[];
extern uint32_t _sbss[];
extern uint32_t _ebss[];
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);

int main(void);
void Reset_Handler(void);
void Fault_Handler(void);
void Default_Handler(void);

/* Painted over the free stack at reset so that a test image can report the
 * stack's high-water mark (startup_stack_high_water()). */
#define STACK_PAINT 0xA5C3E1F0u

/* Coprocessor Access Control Register: CP10 and CP11 (the FPU) full access. */
#define SCB_CPACR (*(volatile uint32_t*)0xE000ED88u)

__attribute__((section(".isr_vector"), used)) void (*const g_vector_table[16])(void) = {
    _estack,                 /* initial main stack pointer */
    Reset_Handler,
    Default_Handler,         /* NMI */
    Fault_Handler,           /* HardFault */
    Fault_Handler,           /* MemManage */
    Fault_Handler,           /* BusFault */
    Fault_Handler,           /* UsageFault */
    0, 0, 0, 0,              /* reserved */
    Default_Handler,         /* SVCall */
    Default_Handler,         /* DebugMonitor */
    0,                       /* reserved */
    Default_Handler,         /* PendSV */
    Default_Handler,         /* SysTick */
};

/* Kept out of line and free of FPU instructions: it runs before the FPU is
 * enabled, and the copy loops must not be turned into memcpy/memset calls
 * that could touch .bss or the FPU before they are ready. */
__attribute__((noreturn, optimize("no-tree-loop-distribute-patterns"))) void Reset_Handler(void) {
  SCB_CPACR |= (0xFu << 20);
  __asm volatile("dsb\n\tisb" ::: "memory");

  for (uint32_t *src = _sidata, *dst = _sdata; dst < _edata;) *dst++ = *src++;
  for (uint32_t* dst = _sbss; dst < _ebss;) *dst++ = 0u;

  /* Paint the free stack, leaving this frame's neighbourhood alone. */
  uint32_t* sp;
  __asm volatile("mov %0, sp" : "=r"(sp));
  for (uint32_t* p = _ebss; p < sp - 16; ++p) *p = STACK_PAINT;

  for (void (**ctor)(void) = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();

  port_exit(main());
}

/* Bytes of stack used so far: from the top of RAM down to the lowest word
 * that no longer holds the paint. */
uint32_t startup_stack_high_water(void) {
  const uint32_t* p = _ebss;
  const uint32_t* top = (const uint32_t*)(uintptr_t)&_estack;
  while (p < top && *p == STACK_PAINT) ++p;
  return (uint32_t)((uintptr_t)top - (uintptr_t)p);
}

void Fault_Handler(void) {
  port_write("fault: hard fault or memory/bus/usage fault\n");
  port_exit(3);
}

void Default_Handler(void) {
  port_write("fault: unexpected exception\n");
  port_exit(4);
}
