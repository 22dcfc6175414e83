/* Allocation counter. In the test_*_noalloc executables alloc_counter.c
 * interposes malloc, calloc, realloc, free and the aligned allocators (the
 * executable's definitions take precedence over libc's for every library in
 * the process, static or shared) and counts every call; in the sanitizer
 * builds, which need the sanitizer's own allocator, alloc_counter_stub.c
 * reports that nothing is counted. */
#ifndef GRASPSPAN_FFI_TESTS_ALLOC_COUNTER_H
#define GRASPSPAN_FFI_TESTS_ALLOC_COUNTER_H

#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Calls of any allocation function so far. */
unsigned long alloc_calls(void);
/** Whether this build counts allocations. */
bool alloc_counting(void);

#ifdef __cplusplus
}
#endif

#endif
