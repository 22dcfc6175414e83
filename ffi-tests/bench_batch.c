/* The C batch filter's cost per grasp, for ffi-tests/bench.sh: reads grasps
   in the reference set's format (28 numbers a line), then times
   graspspan_filter_batch over all of them, PASSES times, and
   graspspan_filter one grasp at a time, PASSES times, in the thread's CPU
   time. Prints one line each, in the format of examples/filter_classes:
     batch (C): N grasps x P, K answers true, X ns per grasp
   Usage: bench_batch FILE [PASSES]. Exit 1 on unreadable input or an error
   status (every grasp of the file must be valid). */
#define _POSIX_C_SOURCE 199309L
#include "data.h"

#include <graspspan.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double cpu_seconds(void) {
  struct timespec ts;
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) {
    return 0.0;
  }
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static size_t count_true(const bool *answers, size_t n) {
  size_t k = 0;
  size_t i;
  for (i = 0; i < n; i++) {
    k += answers[i] ? 1u : 0u;
  }
  return k;
}

static void report(const char *what, size_t n, long passes, size_t answers_true,
                   double seconds) {
  printf("%s: %lu grasps x %ld, %lu answers true, %.1f ns per grasp\n", what,
         (unsigned long)n, passes, (unsigned long)answers_true,
         seconds / ((double)n * (double)passes) * 1e9);
}

int main(int argc, char **argv) {
  graspspan_grasp *grasps = NULL;
  bool *answers;
  size_t n;
  size_t total = 0;
  long passes = argc > 2 ? strtol(argv[2], NULL, 10) : 10;
  long p;
  size_t i;
  double start;
  if (argc < 2 || passes < 1) {
    fprintf(stderr, "usage: bench_batch FILE [PASSES]\n");
    return 1;
  }
  n = read_grasps(argv[1], &grasps);
  answers = (bool *)calloc(n > 0 ? n : 1, sizeof *answers);
  if (n == 0 || answers == NULL) {
    free(grasps);
    free(answers);
    return 1;
  }
  start = cpu_seconds();
  for (p = 0; p < passes; p++) {
    if (graspspan_filter_batch(grasps, n, answers) != GRASPSPAN_STATUS_OK) {
      fprintf(stderr, "graspspan_filter_batch: error status\n");
      return 1;
    }
    total += count_true(answers, n);
  }
  report("batch (C)", n, passes, total, cpu_seconds() - start);
  total = 0;
  start = cpu_seconds();
  for (p = 0; p < passes; p++) {
    for (i = 0; i < n; i++) {
      if (graspspan_filter(&grasps[i], &answers[i]) != GRASPSPAN_STATUS_OK) {
        fprintf(stderr, "graspspan_filter: error status\n");
        return 1;
      }
    }
    total += count_true(answers, n);
  }
  report("mix (C)", n, passes, total, cpu_seconds() - start);
  free(grasps);
  free(answers);
  return 0;
}
