/* Stand-in for alloc_counter.c in sanitizer builds (see alloc_counter.h). */
#include "alloc_counter.h"

unsigned long alloc_calls(void) { return 0; }
bool alloc_counting(void) { return false; }
