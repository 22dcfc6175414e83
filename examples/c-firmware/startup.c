/* Minimal Cortex-M4F startup for QEMU mps2-an386: the vector table, a reset
 * handler that enables the FPU (the Rust kernel is built for eabihf and uses
 * it), copies .data, zeroes .bss, opens newlib's semihosting stdio and calls
 * main, and fault handlers that stop QEMU with a failure status. */
#include <stdint.h>
#include "semihost.h"

extern uint32_t __data_load, __data_start, __data_end, __bss_start__, __bss_end__, __stack_top;
extern int main(void);
extern void initialise_monitor_handles(void);
extern void __libc_init_array(void);

#define SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)

void Reset_Handler(void)
{
    /* Full access to CP10/CP11 (the FPU) before any float instruction. */
    SCB_CPACR |= 0xFu << 20;
    __asm volatile("dsb\n\tisb" ::: "memory");
    for (uint32_t *s = &__data_load, *d = &__data_start; d < &__data_end;)
        *d++ = *s++;
    for (uint32_t *d = &__bss_start__; d < &__bss_end__;)
        *d++ = 0;
    initialise_monitor_handles();
    __libc_init_array();
    semihost_exit(main() == 0);
}

static void Fault_Handler(void)
{
    static const char msg[] = "FAULT: the firmware took a fault exception\n";
    semihost_write0(msg);
    semihost_exit(0);
}

void _init(void) {}
void _fini(void) {}

__attribute__((section(".vectors"), used)) static const void *const vectors[16] = {
    &__stack_top,  Reset_Handler, Fault_Handler, Fault_Handler, Fault_Handler,
    Fault_Handler, Fault_Handler, 0,             0,             0,
    0,             Fault_Handler, Fault_Handler, 0,             Fault_Handler,
    Fault_Handler,
};
