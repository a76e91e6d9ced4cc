/* The platform seam of a nasdqn firmware: everything the library needs
 * from a board is a 64-byte-aligned block of RAM for its storage (a static
 * array) and a stack; everything a firmware around it needs here is a way
 * to say something and a way to stop. startup.c calls main() and, if it
 * returns, port_exit() with its value.
 *
 * Two implementations: port_semihosting.cpp (debugger / qemu semihosting:
 * the test images) and port_uart.cpp (the board's UART: the product-style
 * reference firmware). */
#ifndef NASDQN_CORTEX_M_PORT_H
#define NASDQN_CORTEX_M_PORT_H

#ifdef __cplusplus
extern "C" {
#endif

/* Writes a NUL-terminated string to the outside world. */
void port_write(const char* text);

/* Ends the program: 0 for success. Boards without a host may never return
 * control to anyone; they stop here. */
__attribute__((noreturn)) void port_exit(int code);

#ifdef __cplusplus
}
#endif

#endif
