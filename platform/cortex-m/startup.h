/* What startup.c offers the rest of a firmware. */
#ifndef NASDQN_CORTEX_M_STARTUP_H
#define NASDQN_CORTEX_M_STARTUP_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bytes of stack used since reset (the deepest point reached so far),
 * measured from the paint Reset_Handler put on the free stack. */
uint32_t startup_stack_high_water(void);

#ifdef __cplusplus
}
#endif

#endif
