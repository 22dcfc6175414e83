/* Reader of the reference set in tests/data/ (format: tests/data/README.md)
 * and the published certificate checks (force, torque, wrench), shared by the
 * C99 and C++17 tests. The checks are computed in double from the float inputs: every
 * product of two floats is exact in double, and the remaining roundings
 * (~1e-16 relative) are far below the published slack of 1e-5. */
#ifndef GRASPSPAN_FFI_TESTS_DATA_H
#define GRASPSPAN_FFI_TESTS_DATA_H

#include <stdbool.h>
#include <stddef.h>

#include <graspspan.h>

#ifdef __cplusplus
extern "C" {
#endif

/** One label line: family force t0 t1 t2 t3 closure (1 yes, 0 no, 2 band). */
typedef struct labels {
  int force;
  int torques[4];
  int closure;
} labels;

/** Reads every grasp of a file (28 numbers a line) into a malloc'ed array;
 * returns the count, or 0 on error (*out is then NULL). */
size_t read_grasps(const char *path, graspspan_grasp **out);

/** Reads every label line into a malloc'ed array; returns the count. */
size_t read_labels(const char *path, labels **out);

/** A 0/1/2 label agrees with an answer (2, the tolerance band, accepts both). */
bool label_agrees(int label, bool answer);

/** The published force certificate check: v.n >= |n||v|(sin(theta) - 1e-5), every contact. */
bool force_certificate_ok(const graspspan_contact *c, size_t count, graspspan_vec3 v);

/** The published torque certificate check about o: u = v x (p - o),
 * u.n >= |n|(|u| sin(theta) - 1e-5 |v||p - o|), every contact. */
bool torque_certificate_ok(const graspspan_contact *c, size_t count, graspspan_vec3 o,
                           graspspan_vec3 v);

/** The published wrench certificate check: g = force + torque x (p - o),
 * g.n >= |n|(|g| sin(theta) - 1e-5(|force| + |torque||p - o|)), every contact. */
bool wrench_certificate_ok(const graspspan_grasp *g, const graspspan_closure *c);

/** The status a grasp must get, derived from its values: for the first bad
 * contact, NON_FINITE if a value is NaN or infinite, else ZERO_NORMAL, else
 * NEGATIVE_FRICTION; OK if no contact is bad. */
graspspan_status expected_status(const graspspan_grasp *g);

#ifdef __cplusplus
}
#endif

#endif
