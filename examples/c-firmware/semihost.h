/* Two semihosting calls made directly (BKPT 0xAB), independent of newlib:
 * SYS_WRITE0 and SYS_EXIT with ADP_Stopped_ApplicationExit (QEMU exits 0)
 * or ADP_Stopped_RunTimeErrorUnknown (QEMU exits 1). */
#ifndef SEMIHOST_H
#define SEMIHOST_H

static inline int semihost_call(int op, const void *arg)
{
    register int r0 __asm__("r0") = op;
    register const void *r1 __asm__("r1") = arg;
    __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static inline void semihost_write0(const char *s) { semihost_call(0x04, s); }

__attribute__((noreturn)) static inline void semihost_exit(int success)
{
    semihost_call(0x18, (const void *)(success ? 0x20026 : 0x20023));
    for (;;)
        __asm volatile("wfi");
}

#endif
