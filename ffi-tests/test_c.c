/* C99 test of every entry point of graspspan.h, built against the installed
 * package. Usage: test_c DATA_DIR (the repository's tests/data).
 *
 * - the reference set: every 0/1 label of the five filter tests and of the
 *   complete test, every certificate checked independently (data.c);
 * - every grasp of bad.txt refused by every entry point with the status its
 *   values call for, outputs untouched;
 * - NULL for each pointer argument, count = 0, counts > 4, facets out of
 *   range, non-finite origins, unknown status codes, the version;
 * - the certificate verifiers on the library's certificates and their
 *   opposites, against the independent checks of data.c;
 * - the batches with the first invalid grasp's index (plain, strided from a
 *   struct-of-arrays, an N x 4 x 3 array and a padded vertex buffer, and on
 *   several threads when GRASPSPAN_PARALLEL is defined), equal to the
 *   single-grasp calls; every bad layout and NULL argument refused;
 * - the complete test's three-way verdict: verdict and force_closure agree,
 *   every witness accepted by graspspan_verify_closure_witness and refused
 *   with a force negated, no witness without FORCE_CLOSURE; NULL pointers,
 *   contact indices above 3 and bad grasps refused, nothing written;
 * - in the *_noalloc builds, no library call allocates (alloc_counter.c),
 *   except the *_parallel batches with more than one thread (LIB_THREADS).
 * Ends with "N passed, M failed"; exits non-zero on any failure. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <graspspan.h>

#include "alloc_counter.h"
#include "data.h"

static unsigned long passed;
static unsigned long failed;

static void check(bool ok, const char *what, long item) {
  if (ok) {
    passed++;
    return;
  }
  failed++;
  if (failed <= 30) {
    fprintf(stderr, "FAIL: %s (item %ld)\n", what, item);
  }
}

#define CHECK(cond, item) check((cond), #cond, (long)(item))

/* Every library call goes through LIB / LIBSTR: the call must not allocate. */
static unsigned long allocs_before;
static graspspan_status lib_status;
static const char *lib_string;
static void no_alloc(const char *call) {
  check(alloc_calls() == allocs_before, call, -1);
}
#define LIB(call) \
  (allocs_before = alloc_calls(), lib_status = (call), no_alloc("no allocation in " #call), lib_status)
#define LIBSTR(call) \
  (allocs_before = alloc_calls(), lib_string = (call), no_alloc("no allocation in " #call), lib_string)

/* A call that may allocate (a parallel batch starting threads). */
#define LIB_THREADS(call) (call)

static const graspspan_vec3 ORIGIN = {0.0f, 0.0f, 0.0f};

static char *path_join(const char *dir, const char *name) {
  size_t n = strlen(dir) + strlen(name) + 2;
  char *p = (char *)malloc(n);
  if (p != NULL) {
    snprintf(p, n, "%s/%s", dir, name);
  }
  return p;
}

static bool vec_is_zero(graspspan_vec3 v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

/* A grasp on a regular tetrahedron pushing toward its centre, mu = 0.5:
 * force closure (hand-derived; see tests/capi.rs). */
static graspspan_grasp tetrahedron_grasp(void) {
  static const float p[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  graspspan_grasp g;
  int k;
  for (k = 0; k < 4; k++) {
    graspspan_contact *c = &g.contacts[k];
    c->position.x = p[k][0];
    c->position.y = p[k][1];
    c->position.z = p[k][2];
    c->normal.x = -p[k][0];
    c->normal.y = -p[k][1];
    c->normal.z = -p[k][2];
    c->mu = 0.5f;
  }
  return g;
}

static void test_version_and_layout(void) {
  char expected[64];
  const char *v = LIBSTR(graspspan_version());
  snprintf(expected, sizeof expected, "%d.%d.%d", GRASPSPAN_VERSION_MAJOR, GRASPSPAN_VERSION_MINOR,
           GRASPSPAN_VERSION_PATCH);
  CHECK(v != NULL && strcmp(v, GRASPSPAN_VERSION_STRING) == 0, 0);
  CHECK(strcmp(expected, GRASPSPAN_VERSION_STRING) == 0, 0);
  CHECK(sizeof(graspspan_vec3) == 12 && sizeof(graspspan_contact) == 28, 0);
  CHECK(sizeof(graspspan_grasp) == 112 && sizeof(graspspan_report) == 68, 0);
  CHECK(sizeof(graspspan_closure) == 260 && sizeof(graspspan_status) == 4, 0);
  CHECK(sizeof(graspspan_verdict) == 4 && offsetof(graspspan_closure, verdict) == 4, 0);
  CHECK(offsetof(graspspan_report, torques_span) == 1 && offsetof(graspspan_report, passes) == 5, 0);
  CHECK(offsetof(graspspan_report, force_certificate) == 8, 0);
  CHECK(offsetof(graspspan_report, torque_certificates) == 20, 0);
  CHECK(offsetof(graspspan_closure, certificate_force) == 8, 0);
  CHECK(offsetof(graspspan_closure, certificate_origin) == 32, 0);
  CHECK(offsetof(graspspan_closure, witness_contacts) == 44, 0);
  CHECK(offsetof(graspspan_closure, witness_forces) == 72, 0);
  CHECK(offsetof(graspspan_closure, witness_extra_count) == 156, 0);
  CHECK(offsetof(graspspan_closure, witness_extra_contacts) == 160, 0);
  CHECK(offsetof(graspspan_closure, witness_extra_forces) == 180, 0);
  CHECK(offsetof(graspspan_closure, witness_extra_weights) == 240, 0);
  CHECK(GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE == 0 && GRASPSPAN_VERDICT_FORCE_CLOSURE == 1 &&
            GRASPSPAN_VERDICT_UNDECIDED == 2,
        0);
}

/* The grasp quality: a force-closure tetrahedron grasp gets a certified,
 * converged interval (lower > 0, within the 1e-3 tolerance); one whose
 * fingers all push along +z gets [0, 0]; every bad parameter gets its
 * status and leaves the output untouched; NULL for each pointer. */
static void test_quality(void) {
  static const float p[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  graspspan_grasp g, up;
  graspspan_quality_config c, bad;
  graspspan_quality q, untouched;
  int i;
  for (i = 0; i < 4; i++) {
    graspspan_contact k;
    k.position.x = p[i][0]; k.position.y = p[i][1]; k.position.z = p[i][2];
    k.normal.x = -p[i][0]; k.normal.y = -p[i][1]; k.normal.z = -p[i][2];
    k.mu = 0.5f;
    g.contacts[i] = k;
    k.normal.x = 0; k.normal.y = 0; k.normal.z = 1;
    up.contacts[i] = k;
  }
  CHECK(sizeof(graspspan_quality_config) == 24 && sizeof(graspspan_quality) == 44, 0);
  CHECK(graspspan_quality_config_default(&g, &c) == GRASPSPAN_STATUS_OK, 0);
  CHECK(c.tolerance == 1e-3f && c.torque_scale > 1.7f && c.torque_scale < 1.8f, 0);
  CHECK(graspspan_grasp_quality(&g, &c, &q) == GRASPSPAN_STATUS_OK, 0);
  CHECK(q.force_closure && q.exit == 0 && q.lower > 0 && q.lower <= q.upper, 0);
  CHECK(q.upper - q.lower <= 1e-3f * q.upper, 0);
  CHECK(graspspan_grasp_quality(&up, &c, &q) == GRASPSPAN_STATUS_OK, 1);
  CHECK(!q.force_closure && q.lower == 0 && q.upper == 0, 1);
  memset(&untouched, 0x5a, sizeof untouched);
  for (i = 0; i < 4; i++) {
    bad = c;
    if (i == 0) bad.torque_scale = 0;
    if (i == 1) bad.torque_scale = -1;
    if (i == 2) bad.tolerance = 0;
    if (i == 3) bad.tolerance = (float)INFINITY;
    q = untouched;
    CHECK(graspspan_grasp_quality(&g, &bad, &q) == GRASPSPAN_STATUS_INVALID_ARGUMENT, i);
    CHECK(memcmp(&q, &untouched, sizeof q) == 0, i);
  }
  bad = c;
  bad.center.y = (float)NAN;
  CHECK(graspspan_grasp_quality(&g, &bad, &q) == GRASPSPAN_STATUS_NON_FINITE, 0);
  CHECK(graspspan_quality_config_default(NULL, &c) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(graspspan_quality_config_default(&g, NULL) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(graspspan_grasp_quality(NULL, &c, &q) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(graspspan_grasp_quality(&g, NULL, &q) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(graspspan_grasp_quality(&g, &c, NULL) == GRASPSPAN_STATUS_NULL_POINTER, 0);
}

static void test_status_strings(void) {
  static const uint32_t unknown[] = {6, 7, 99, 0x80000000u, UINT32_MAX};
  const char *known[6];
  const char *u0 = LIBSTR(graspspan_status_str(6));
  uint32_t i;
  uint32_t j;
  for (i = 0; i < 6; i++) {
    known[i] = LIBSTR(graspspan_status_str(i));
    CHECK(known[i] != NULL && strlen(known[i]) > 0, i);
  }
  for (i = 0; i < 6; i++) {
    for (j = i + 1; j < 6; j++) {
      CHECK(strcmp(known[i], known[j]) != 0, i * 10 + j);
    }
  }
  CHECK(u0 != NULL, 6);
  for (i = 0; i < sizeof unknown / sizeof unknown[0]; i++) {
    const char *s = LIBSTR(graspspan_status_str(unknown[i]));
    CHECK(s != NULL && strcmp(s, u0) == 0, unknown[i]);
    for (j = 0; j < 6; j++) {
      CHECK(strcmp(s, known[j]) != 0, unknown[i]);
    }
  }
  CHECK(GRASPSPAN_STATUS_OK == 0 && GRASPSPAN_STATUS_INVALID_ARGUMENT == 5, 0);
}

static void test_null_and_counts(void) {
  graspspan_grasp g = tetrahedron_grasp();
  graspspan_report r;
  graspspan_closure c;
  bool b = true;
  bool one[1] = {true};
  memset(&r, 0x5a, sizeof r);
  memset(&c, 0x5a, sizeof c);
  CHECK(LIB(graspspan_filter(NULL, &b)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter(&g, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_report(NULL, &r)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_report(&g, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch(NULL, 1, one)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch(&g, 1, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_forces_span(NULL, 4, &b)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_forces_span(g.contacts, 4, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_torques_span(NULL, 4, ORIGIN, &b)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_torques_span(g.contacts, 4, ORIGIN, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_force_closure(NULL, &c)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_force_closure(&g, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_force_closure_gjk(NULL, 32, &c)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_force_closure_gjk(&g, 32, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(b && one[0], 0);

  /* count = 0: an empty batch is fine, with or without arrays. */
  CHECK(LIB(graspspan_filter_batch(NULL, 0, NULL)) == GRASPSPAN_STATUS_OK, 0);
  CHECK(LIB(graspspan_filter_batch(&g, 0, one)) == GRASPSPAN_STATUS_OK && one[0], 0);
  /* The span tests take 1 to 4 contacts. */
  CHECK(LIB(graspspan_forces_span(NULL, 0, &b)) == GRASPSPAN_STATUS_INVALID_ARGUMENT, 0);
  CHECK(LIB(graspspan_forces_span(g.contacts, 0, &b)) == GRASPSPAN_STATUS_INVALID_ARGUMENT, 0);
  CHECK(LIB(graspspan_forces_span(g.contacts, 5, &b)) == GRASPSPAN_STATUS_INVALID_ARGUMENT, 5);
  CHECK(LIB(graspspan_forces_span(g.contacts, SIZE_MAX, &b)) == GRASPSPAN_STATUS_INVALID_ARGUMENT, 0);
  CHECK(LIB(graspspan_torques_span(NULL, 0, ORIGIN, &b)) == GRASPSPAN_STATUS_INVALID_ARGUMENT, 0);
  CHECK(LIB(graspspan_torques_span(g.contacts, 5, ORIGIN, &b)) == GRASPSPAN_STATUS_INVALID_ARGUMENT, 5);
  CHECK(LIB(graspspan_filter_batch(&g, SIZE_MAX, one)) == GRASPSPAN_STATUS_INVALID_ARGUMENT, 0);
  CHECK(b && one[0], 0);
  {
    const uint32_t bad_facets[] = {0, 1, 2, 65, 1000, UINT32_MAX};
    size_t i;
    for (i = 0; i < sizeof bad_facets / sizeof bad_facets[0]; i++) {
      CHECK(LIB(graspspan_force_closure_gjk(&g, bad_facets[i], &c)) ==
                GRASPSPAN_STATUS_INVALID_ARGUMENT,
            bad_facets[i]);
    }
  }
  {
    graspspan_vec3 o = ORIGIN;
    o.y = INFINITY;
    CHECK(LIB(graspspan_torques_span(g.contacts, 4, o, &b)) == GRASPSPAN_STATUS_NON_FINITE, 0);
    o.y = NAN;
    CHECK(LIB(graspspan_torques_span(g.contacts, 4, o, &b)) == GRASPSPAN_STATUS_NON_FINITE, 0);
  }
  /* Nothing above may have written the outputs. */
  {
    graspspan_report r0;
    graspspan_closure c0;
    memset(&r0, 0x5a, sizeof r0);
    memset(&c0, 0x5a, sizeof c0);
    CHECK(memcmp(&r, &r0, sizeof r) == 0 && memcmp(&c, &c0, sizeof c) == 0, 0);
  }
  /* The hand-derived grasp: force closure, exactly and for the baseline. */
  CHECK(LIB(graspspan_filter(&g, &b)) == GRASPSPAN_STATUS_OK && b, 0);
  CHECK(LIB(graspspan_force_closure(&g, &c)) == GRASPSPAN_STATUS_OK && c.force_closure, 0);
  CHECK(vec_is_zero(c.certificate_force) && vec_is_zero(c.certificate_torque), 0);
  CHECK(LIB(graspspan_force_closure_gjk(&g, 32, &c)) == GRASPSPAN_STATUS_OK && c.force_closure, 0);
}

static void test_bad(const graspspan_grasp *grasps, size_t n) {
  size_t i;
  bool *passes = (bool *)malloc(n * sizeof *passes);
  CHECK(n == 92 && passes != NULL, n);
  if (passes == NULL) {
    return;
  }
  for (i = 0; i < n; i++) {
    const graspspan_grasp *g = &grasps[i];
    const graspspan_status want = expected_status(g);
    graspspan_report r, r0;
    graspspan_closure c, c0;
    bool b = true;
    memset(&r, 0xa5, sizeof r);
    memset(&c, 0xa5, sizeof c);
    r0 = r;
    c0 = c;
    CHECK(want != GRASPSPAN_STATUS_OK, i + 1);
    CHECK(LIB(graspspan_filter(g, &b)) == want, i + 1);
    CHECK(LIB(graspspan_filter_report(g, &r)) == want, i + 1);
    CHECK(LIB(graspspan_forces_span(g->contacts, 4, &b)) == want, i + 1);
    CHECK(LIB(graspspan_torques_span(g->contacts, 4, ORIGIN, &b)) == want, i + 1);
    CHECK(LIB(graspspan_force_closure(g, &c)) == want, i + 1);
    CHECK(LIB(graspspan_force_closure_gjk(g, 32, &c)) == want, i + 1);
    CHECK(b && memcmp(&r, &r0, sizeof r) == 0 && memcmp(&c, &c0, sizeof c) == 0, i + 1);
    passes[i] = true;
  }
  CHECK(LIB(graspspan_filter_batch(grasps, n, passes)) == expected_status(&grasps[0]), 0);
  for (i = 0; i < n; i++) {
    CHECK(!passes[i], i + 1);
  }
  free(passes);
}

static void test_reference(const graspspan_grasp *grasps, const labels *l, size_t n) {
  size_t i;
  int k;
  bool *batch = (bool *)malloc(n * sizeof *batch);
  CHECK(n == 2800 && batch != NULL, n);
  if (batch == NULL) {
    return;
  }
  CHECK(LIB(graspspan_filter_batch(grasps, n, batch)) == GRASPSPAN_STATUS_OK, 0);
  for (i = 0; i < n; i++) {
    const graspspan_grasp *g = &grasps[i];
    graspspan_report r;
    graspspan_closure c, base;
    bool b = false;
    bool passes = true;
    const long item = (long)i + 1;
    CHECK(LIB(graspspan_filter_report(g, &r)) == GRASPSPAN_STATUS_OK, item);
    CHECK(label_agrees(l[i].force, r.forces_span), item);
    if (r.forces_span) {
      CHECK(vec_is_zero(r.force_certificate), item);
    } else {
      CHECK(force_certificate_ok(g->contacts, 4, r.force_certificate), item);
    }
    CHECK(LIB(graspspan_forces_span(g->contacts, 4, &b)) == GRASPSPAN_STATUS_OK && b == r.forces_span, item);
    passes = r.forces_span;
    for (k = 0; k < 4; k++) {
      graspspan_contact others[3];
      const graspspan_vec3 o = g->contacts[k].position;
      int j, m = 0;
      for (j = 0; j < 4; j++) {
        if (j != k) {
          others[m++] = g->contacts[j];
        }
      }
      CHECK(label_agrees(l[i].torques[k], r.torques_span[k]), item);
      CHECK(LIB(graspspan_torques_span(others, 3, o, &b)) == GRASPSPAN_STATUS_OK && b == r.torques_span[k],
            item);
      if (r.torques_span[k]) {
        CHECK(vec_is_zero(r.torque_certificates[k]), item);
      } else {
        CHECK(torque_certificate_ok(g->contacts, 4, o, r.torque_certificates[k]), item);
      }
      passes = passes && r.torques_span[k];
    }
    CHECK(r.passes == passes, item);
    CHECK(LIB(graspspan_filter(g, &b)) == GRASPSPAN_STATUS_OK && b == passes && batch[i] == passes, item);

    CHECK(LIB(graspspan_force_closure(g, &c)) == GRASPSPAN_STATUS_OK, item);
    CHECK(label_agrees(l[i].closure, c.force_closure), item);
    CHECK(c.force_closure ? passes : wrench_certificate_ok(g, &c), item);
    CHECK(LIB(graspspan_force_closure_gjk(g, 32, &base)) == GRASPSPAN_STATUS_OK, item);
    /* Inscribed pyramids: baseline "force closure" implies force closure. */
    CHECK(!base.force_closure || (c.force_closure && l[i].closure != 0), item);
  }
  free(batch);
}

static graspspan_vec3 negated(graspspan_vec3 v) {
  graspspan_vec3 n;
  n.x = -v.x;
  n.y = -v.y;
  n.z = -v.z;
  return n;
}

/* The verifiers accept every certificate the library gives (each checked
 * independently by data.c) and answer for the opposite directions what the
 * independent check answers. */
static void test_verifiers_reference(const graspspan_grasp *grasps, size_t n) {
  size_t i;
  int k;
  unsigned long refuted = 0;
  for (i = 0; i < n; i++) {
    const graspspan_grasp *g = &grasps[i];
    const long item = (long)i + 1;
    graspspan_report r;
    graspspan_closure c;
    bool holds = false;
    CHECK(LIB(graspspan_filter_report(g, &r)) == GRASPSPAN_STATUS_OK, item);
    CHECK(LIB(graspspan_force_closure(g, &c)) == GRASPSPAN_STATUS_OK, item);
    if (!r.forces_span) {
      CHECK(LIB(graspspan_verify_force_certificate(g->contacts, 4, r.force_certificate, &holds)) ==
                    GRASPSPAN_STATUS_OK && holds,
            item);
      CHECK(LIB(graspspan_verify_force_certificate(g->contacts, 4, negated(r.force_certificate),
                                                   &holds)) == GRASPSPAN_STATUS_OK &&
                holds == force_certificate_ok(g->contacts, 4, negated(r.force_certificate)),
            item);
    }
    for (k = 0; k < 4; k++) {
      const graspspan_vec3 o = g->contacts[k].position;
      const graspspan_vec3 t = r.torque_certificates[k];
      if (r.torques_span[k]) {
        continue;
      }
      CHECK(LIB(graspspan_verify_torque_certificate(g->contacts, 4, o, t, &holds)) ==
                    GRASPSPAN_STATUS_OK && holds,
            item);
      CHECK(LIB(graspspan_verify_torque_certificate(g->contacts, 4, o, negated(t), &holds)) ==
                    GRASPSPAN_STATUS_OK &&
                holds == torque_certificate_ok(g->contacts, 4, o, negated(t)),
            item);
    }
    if (!c.force_closure) {
      graspspan_closure opposite = c;
      refuted++;
      CHECK(LIB(graspspan_verify_wrench_certificate(g, c.certificate_force, c.certificate_torque,
                                                    c.certificate_origin, &holds)) ==
                    GRASPSPAN_STATUS_OK && holds,
            item);
      opposite.certificate_force = negated(c.certificate_force);
      opposite.certificate_torque = negated(c.certificate_torque);
      CHECK(LIB(graspspan_verify_wrench_certificate(g, opposite.certificate_force,
                                                    opposite.certificate_torque,
                                                    opposite.certificate_origin, &holds)) ==
                    GRASPSPAN_STATUS_OK &&
                holds == wrench_certificate_ok(g, &opposite),
            item);
    } else {
      /* Force closure: the all-zero answer is no certificate. */
      CHECK(LIB(graspspan_verify_wrench_certificate(g, c.certificate_force, c.certificate_torque,
                                                    c.certificate_origin, &holds)) ==
                    GRASPSPAN_STATUS_OK && !holds,
            item);
    }
  }
  CHECK(refuted > 100, refuted);
}

/* Bad contacts, NULL pointers, counts and origins the verifiers refuse,
 * without writing the answer. */
static void test_verifiers_refuse(const graspspan_grasp *bad, size_t nbad) {
  const graspspan_grasp g = tetrahedron_grasp();
  const graspspan_vec3 up = {0.0f, 0.0f, 1.0f};
  graspspan_vec3 o = ORIGIN;
  bool holds = true;
  size_t i;
  for (i = 0; i < nbad; i++) {
    const graspspan_status want = expected_status(&bad[i]);
    CHECK(LIB(graspspan_verify_force_certificate(bad[i].contacts, 4, up, &holds)) == want, i + 1);
    CHECK(LIB(graspspan_verify_torque_certificate(bad[i].contacts, 4, ORIGIN, up, &holds)) == want,
          i + 1);
    CHECK(LIB(graspspan_verify_wrench_certificate(&bad[i], up, up, ORIGIN, &holds)) == want, i + 1);
  }
  CHECK(LIB(graspspan_verify_force_certificate(NULL, 4, up, &holds)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_verify_force_certificate(g.contacts, 4, up, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_verify_torque_certificate(NULL, 4, ORIGIN, up, &holds)) ==
            GRASPSPAN_STATUS_NULL_POINTER,
        0);
  CHECK(LIB(graspspan_verify_torque_certificate(g.contacts, 4, ORIGIN, up, NULL)) ==
            GRASPSPAN_STATUS_NULL_POINTER,
        0);
  CHECK(LIB(graspspan_verify_wrench_certificate(NULL, up, up, ORIGIN, &holds)) ==
            GRASPSPAN_STATUS_NULL_POINTER,
        0);
  CHECK(LIB(graspspan_verify_wrench_certificate(&g, up, up, ORIGIN, NULL)) == GRASPSPAN_STATUS_NULL_POINTER,
        0);
  CHECK(LIB(graspspan_verify_force_certificate(g.contacts, 0, up, &holds)) ==
            GRASPSPAN_STATUS_INVALID_ARGUMENT,
        0);
  CHECK(LIB(graspspan_verify_force_certificate(g.contacts, 5, up, &holds)) ==
            GRASPSPAN_STATUS_INVALID_ARGUMENT,
        5);
  CHECK(LIB(graspspan_verify_torque_certificate(g.contacts, SIZE_MAX, ORIGIN, up, &holds)) ==
            GRASPSPAN_STATUS_INVALID_ARGUMENT,
        0);
  o.z = NAN;
  CHECK(LIB(graspspan_verify_torque_certificate(g.contacts, 4, o, up, &holds)) == GRASPSPAN_STATUS_NON_FINITE,
        0);
  CHECK(holds, 0);
  /* Zero and non-finite directions are no certificate (answered false). */
  CHECK(LIB(graspspan_verify_force_certificate(g.contacts, 4, ORIGIN, &holds)) == GRASPSPAN_STATUS_OK && !holds,
        0);
  holds = true;
  CHECK(LIB(graspspan_verify_force_certificate(g.contacts, 4, o, &holds)) == GRASPSPAN_STATUS_OK && !holds, 0);
  holds = true;
  CHECK(LIB(graspspan_verify_wrench_certificate(&g, o, ORIGIN, ORIGIN, &holds)) == GRASPSPAN_STATUS_OK && !holds,
        0);
}

/* A bool output poisoned before a call that must write nothing, and read
 * back as a byte (never as a bool). */
#define UNTOUCHED_BYTE 0x5a
static void poison(bool *holds) { memset(holds, UNTOUCHED_BYTE, sizeof *holds); }
static bool untouched(const bool *holds) {
  unsigned char b;
  memcpy(&b, holds, 1);
  return b == UNTOUCHED_BYTE;
}

static bool certificate_is_zero(const graspspan_closure *c) {
  return vec_is_zero(c->certificate_force) && vec_is_zero(c->certificate_torque) &&
         vec_is_zero(c->certificate_origin);
}

static bool witness_is_zero(const graspspan_closure *c) {
  int j;
  bool zero = true;
  for (j = 0; j < 7; j++) {
    zero = zero && c->witness_contacts[j] == 0 && vec_is_zero(c->witness_forces[j]);
  }
  return zero;
}

/* Each witness entry names a contact 0..3 and pushes into it: f.n > 0 in
 * double (each product of two floats is exact; a witness force lies
 * strictly inside its cone, far from f.n = 0). */
static bool witness_points_inward(const graspspan_grasp *g, const graspspan_closure *c) {
  int j;
  for (j = 0; j < 7; j++) {
    const graspspan_vec3 f = c->witness_forces[j];
    graspspan_vec3 n;
    if (c->witness_contacts[j] > 3) {
      return false;
    }
    n = g->contacts[c->witness_contacts[j]].normal;
    if (!((double)f.x * n.x + (double)f.y * n.y + (double)f.z * n.z > 0.0)) {
      return false;
    }
  }
  return true;
}

/* The three-way verdict on the reference set: verdict and force_closure
 * agree; every 1 label is FORCE_CLOSURE and every 0 label
 * NOT_FORCE_CLOSURE; a FORCE_CLOSURE answer carries no certificate and a
 * witness graspspan_verify_closure_witness accepts, and with any one force
 * negated (outside its cone) the witness is refused; a NOT_FORCE_CLOSURE
 * answer carries an all-zero witness (which proves nothing) and a
 * certificate the independent check of data.c accepts; an UNDECIDED answer
 * carries no proof. */
static void test_witnesses_reference(const graspspan_grasp *grasps, const labels *l, size_t n) {
  size_t i;
  size_t witnessed = 0, refuted = 0, undecided = 0, negations = 0;
  for (i = 0; i < n; i++) {
    const graspspan_grasp *g = &grasps[i];
    const long item = (long)(i + 1);
    graspspan_closure c;
    bool holds;
    int j;
    CHECK(LIB(graspspan_force_closure(g, &c)) == GRASPSPAN_STATUS_OK, item);
    CHECK(c.verdict <= GRASPSPAN_VERDICT_UNDECIDED, item);
    CHECK(c.force_closure == (c.verdict == GRASPSPAN_VERDICT_FORCE_CLOSURE), item);
    CHECK(l[i].closure != 1 || c.verdict == GRASPSPAN_VERDICT_FORCE_CLOSURE, item);
    CHECK(l[i].closure != 0 || c.verdict == GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE, item);
    if (c.verdict == GRASPSPAN_VERDICT_FORCE_CLOSURE) {
      witnessed++;
      CHECK(certificate_is_zero(&c) && witness_points_inward(g, &c), item);
      holds = false;
      CHECK(LIB(graspspan_verify_closure_witness(g, c.witness_contacts, c.witness_forces, &holds)) ==
                    GRASPSPAN_STATUS_OK &&
                holds,
            item);
      for (j = 0; j < 7; j++) {
        graspspan_vec3 f[7];
        memcpy(f, c.witness_forces, sizeof f);
        f[j] = negated(f[j]);
        holds = true;
        CHECK(LIB(graspspan_verify_closure_witness(g, c.witness_contacts, f, &holds)) == GRASPSPAN_STATUS_OK &&
                  !holds,
              item * 10 + j);
        negations++;
      }
    } else if (c.verdict == GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE) {
      refuted++;
      CHECK(witness_is_zero(&c) && wrench_certificate_ok(g, &c), item);
      holds = true;
      CHECK(LIB(graspspan_verify_closure_witness(g, c.witness_contacts, c.witness_forces, &holds)) ==
                    GRASPSPAN_STATUS_OK &&
                !holds,
            item);
    } else {
      undecided++;
      CHECK(certificate_is_zero(&c) && witness_is_zero(&c), item);
    }
  }
  CHECK(witnessed >= 700 && refuted >= 2000 && undecided <= 5, (long)witnessed);
  CHECK(negations == 7 * witnessed, (long)negations);
}

/* graspspan_verify_closure_witness refuses NULL for each pointer
 * (NULL_POINTER), a contact index above 3 in any entry
 * (INVALID_ARGUMENT) and every grasp of bad.txt (the status its values
 * call for), writing nothing each time; the linearized baseline leaves the
 * witness zero. */
static void test_witness_arguments(const graspspan_grasp *bad, size_t nbad) {
  static const uint32_t bad_indices[] = {4, 5, 255, 65536, UINT32_MAX};
  const graspspan_grasp g = tetrahedron_grasp();
  graspspan_closure c, base;
  bool holds;
  size_t i, k;
  int j;
  CHECK(LIB(graspspan_force_closure(&g, &c)) == GRASPSPAN_STATUS_OK && c.verdict == GRASPSPAN_VERDICT_FORCE_CLOSURE,
        0);
  holds = false;
  CHECK(LIB(graspspan_verify_closure_witness(&g, c.witness_contacts, c.witness_forces, &holds)) ==
                GRASPSPAN_STATUS_OK &&
            holds,
        0);
  poison(&holds);
  CHECK(LIB(graspspan_verify_closure_witness(NULL, c.witness_contacts, c.witness_forces, &holds)) ==
                GRASPSPAN_STATUS_NULL_POINTER &&
            untouched(&holds),
        0);
  CHECK(LIB(graspspan_verify_closure_witness(&g, NULL, c.witness_forces, &holds)) == GRASPSPAN_STATUS_NULL_POINTER &&
            untouched(&holds),
        1);
  CHECK(LIB(graspspan_verify_closure_witness(&g, c.witness_contacts, NULL, &holds)) == GRASPSPAN_STATUS_NULL_POINTER &&
            untouched(&holds),
        2);
  CHECK(LIB(graspspan_verify_closure_witness(&g, c.witness_contacts, c.witness_forces, NULL)) ==
            GRASPSPAN_STATUS_NULL_POINTER,
        3);
  for (j = 0; j < 7; j++) {
    for (k = 0; k < sizeof bad_indices / sizeof bad_indices[0]; k++) {
      uint32_t idx[7];
      memcpy(idx, c.witness_contacts, sizeof idx);
      idx[j] = bad_indices[k];
      poison(&holds);
      CHECK(LIB(graspspan_verify_closure_witness(&g, idx, c.witness_forces, &holds)) ==
                    GRASPSPAN_STATUS_INVALID_ARGUMENT &&
                untouched(&holds),
            j * 10 + (long)k);
    }
  }
  for (i = 0; i < nbad; i++) {
    poison(&holds);
    CHECK(LIB(graspspan_verify_closure_witness(&bad[i], c.witness_contacts, c.witness_forces, &holds)) ==
                  expected_status(&bad[i]) &&
              untouched(&holds),
          i + 1);
  }
  CHECK(LIB(graspspan_force_closure_gjk(&g, 32, &base)) == GRASPSPAN_STATUS_OK && base.force_closure &&
            witness_is_zero(&base) && certificate_is_zero(&base),
        0);
}

/* Two frictionless contacts pushing against each other along one line
 * (the other two frictional): every simplex of seven wrenches has the
 * origin on a face, so the witness needs extra forces (f32 bit patterns of
 * position, normal and mu per contact). */
static graspspan_grasp opposed_frictionless_grasp(void) {
  static const uint32_t bits[4][7] = {
      {0x40ae091b, 0x40ceb661, 0x40077e87, 0xbef6fe6a, 0xbf525a4f, 0x3e9b62e9, 0x3f0a472d},
      {0xc0d47fad, 0xc10ce4c5, 0x40a6edd2, 0x3ef6fe6a, 0x3f525a4f, 0xbe9b62e9, 0x3ee2a217},
      {0xc0b6a5e9, 0xbff9b49c, 0xc0d1ce6f, 0x3ec58799, 0x3de4d9b8, 0x3f6a713a, 0x00000000},
      {0x3fdf0cd8, 0x3e541093, 0x41320f3d, 0xbec58799, 0xbde4d9b8, 0xbf6a713a, 0x00000000},
  };
  graspspan_grasp g;
  float v[7];
  int i, k;
  for (i = 0; i < 4; i++) {
    for (k = 0; k < 7; k++) {
      memcpy(&v[k], &bits[i][k], sizeof(float));
    }
    g.contacts[i].position.x = v[0];
    g.contacts[i].position.y = v[1];
    g.contacts[i].position.z = v[2];
    g.contacts[i].normal.x = v[3];
    g.contacts[i].normal.y = v[4];
    g.contacts[i].normal.z = v[5];
    g.contacts[i].mu = v[6];
  }
  return g;
}

/* graspspan_verify_closure_proof: the extended witness of the opposed
 * frictionless grasp holds (and the seven-force check alone refuses it);
 * it is refused with an extra weight negated or its extras dropped, and
 * with an extra count above 5, an extra contact above 3 or a verdict code
 * above 2 is INVALID_ARGUMENT; NULL pointers are NULL_POINTER; a
 * certificate answer holds, an undecided one does not; nothing is written
 * on an error. */
static void test_closure_proof(void) {
  const graspspan_grasp g = opposed_frictionless_grasp(), t = tetrahedron_grasp();
  graspspan_closure c, m, e;
  graspspan_grasp s = t;
  bool holds = false;
  CHECK(LIB(graspspan_force_closure(&g, &c)) == GRASPSPAN_STATUS_OK && c.verdict == GRASPSPAN_VERDICT_FORCE_CLOSURE &&
            c.witness_extra_count > 0 && c.witness_extra_count <= 5,
        0);
  CHECK(LIB(graspspan_verify_closure_proof(&g, &c, &holds)) == GRASPSPAN_STATUS_OK && holds, 0);
  CHECK(LIB(graspspan_verify_closure_witness(&g, c.witness_contacts, c.witness_forces, &holds)) ==
                GRASPSPAN_STATUS_OK &&
            !holds,
        0);
  m = c;
  m.witness_extra_weights[0] = -m.witness_extra_weights[0];
  CHECK(LIB(graspspan_verify_closure_proof(&g, &m, &holds)) == GRASPSPAN_STATUS_OK && !holds, 1);
  m = c;
  m.witness_extra_count = 0;
  CHECK(LIB(graspspan_verify_closure_proof(&g, &m, &holds)) == GRASPSPAN_STATUS_OK && !holds, 2);
  /* An extra count above 5, an extra contact above 3, a verdict code
   * above 2. */
  {
    int k;
    for (k = 0; k < 3; k++) {
      m = c;
      if (k == 0) {
        m.witness_extra_count = 6;
      } else if (k == 1) {
        m.witness_extra_contacts[0] = 4;
      } else {
        m.verdict = 3;
      }
      poison(&holds);
      CHECK(LIB(graspspan_verify_closure_proof(&g, &m, &holds)) == GRASPSPAN_STATUS_INVALID_ARGUMENT &&
                untouched(&holds),
            3 + k);
    }
  }
  poison(&holds);
  CHECK(LIB(graspspan_verify_closure_proof(NULL, &c, &holds)) == GRASPSPAN_STATUS_NULL_POINTER && untouched(&holds),
        6);
  CHECK(LIB(graspspan_verify_closure_proof(&g, NULL, &holds)) == GRASPSPAN_STATUS_NULL_POINTER && untouched(&holds),
        7);
  CHECK(LIB(graspspan_verify_closure_proof(&g, &c, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 8);
  /* A rejection: the tetrahedron with every normal along +z cannot push
   * in -z. */
  {
    int i;
    for (i = 0; i < 4; i++) {
      s.contacts[i].normal.x = 0.0f;
      s.contacts[i].normal.y = 0.0f;
      s.contacts[i].normal.z = 1.0f;
    }
  }
  CHECK(LIB(graspspan_force_closure(&s, &e)) == GRASPSPAN_STATUS_OK &&
            e.verdict == GRASPSPAN_VERDICT_NOT_FORCE_CLOSURE,
        9);
  CHECK(LIB(graspspan_verify_closure_proof(&s, &e, &holds)) == GRASPSPAN_STATUS_OK && holds, 9);
  e.verdict = GRASPSPAN_VERDICT_UNDECIDED;
  CHECK(LIB(graspspan_verify_closure_proof(&s, &e, &holds)) == GRASPSPAN_STATUS_OK && !holds, 10);
}

/* The batches' answers must equal the single-grasp calls. */
static bool vec_equal(graspspan_vec3 a, graspspan_vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

/* Field by field: the padding after force_closure is unspecified. */
static bool closure_equal(const graspspan_closure *a, const graspspan_closure *b) {
  int j;
  bool same = a->force_closure == b->force_closure && a->verdict == b->verdict &&
              vec_equal(a->certificate_force, b->certificate_force) &&
              vec_equal(a->certificate_torque, b->certificate_torque) &&
              vec_equal(a->certificate_origin, b->certificate_origin);
  for (j = 0; j < 7; j++) {
    same = same && a->witness_contacts[j] == b->witness_contacts[j] &&
           vec_equal(a->witness_forces[j], b->witness_forces[j]);
  }
  same = same && a->witness_extra_count == b->witness_extra_count;
  for (j = 0; j < 5; j++) {
    same = same && a->witness_extra_contacts[j] == b->witness_extra_contacts[j] &&
           vec_equal(a->witness_extra_forces[j], b->witness_extra_forces[j]) &&
           a->witness_extra_weights[j] == b->witness_extra_weights[j];
  }
  return same;
}

/* A batch slot of an invalid grasp: undecided, every proof field zero. */
static bool closure_refused(const graspspan_closure *c) {
  graspspan_closure zero;
  memset(&zero, 0, sizeof zero);
  zero.verdict = GRASPSPAN_VERDICT_UNDECIDED;
  return closure_equal(c, &zero);
}

/* Single-grasp answers of a batch: the filter and the complete test, and
 * the first invalid grasp (count if none) with its status. */
typedef struct batch_answers {
  bool *passes;
  graspspan_closure *closures;
  size_t first;
  graspspan_status status;
} batch_answers;

static bool single_answers(const graspspan_grasp *g, size_t n, batch_answers *a) {
  size_t i;
  a->passes = (bool *)malloc(n * sizeof *a->passes + 1);
  a->closures = (graspspan_closure *)malloc(n * sizeof *a->closures + 1);
  a->first = n;
  a->status = GRASPSPAN_STATUS_OK;
  if (a->passes == NULL || a->closures == NULL) {
    return false;
  }
  for (i = 0; i < n; i++) {
    graspspan_status s = LIB(graspspan_filter(&g[i], &a->passes[i]));
    CHECK(LIB(graspspan_force_closure(&g[i], &a->closures[i])) == s, i);
    if (s != GRASPSPAN_STATUS_OK) {
      a->passes[i] = false;
      /* A batch slot of an invalid grasp: undecided, no proof. */
      memset(&a->closures[i], 0, sizeof a->closures[i]);
      a->closures[i].verdict = GRASPSPAN_VERDICT_UNDECIDED;
      if (a->first == n) {
        a->first = i;
        a->status = s;
      }
    }
  }
  return true;
}

static void free_answers(batch_answers *a) {
  free(a->passes);
  free(a->closures);
}

/* Checks a batch's outputs against the single-grasp answers. */
static void check_batch(const char *what, const batch_answers *want, size_t n, graspspan_status s,
                        size_t first, const bool *passes, const graspspan_closure *closures) {
  size_t i;
  size_t wrong = 0;
  check(s == want->status && first == want->first, what, (long)first);
  for (i = 0; i < n; i++) {
    if ((passes != NULL && passes[i] != want->passes[i]) ||
        (closures != NULL && !closure_equal(&closures[i], &want->closures[i]))) {
      wrong++;
    }
  }
  check(wrong == 0, what, (long)wrong);
}

static void run_array_batches(const char *what, const graspspan_grasp *g, size_t n,
                              const batch_answers *want) {
  bool *passes = (bool *)malloc(n * sizeof *passes + 1);
  graspspan_closure *closures = (graspspan_closure *)malloc(n * sizeof *closures + 1);
  size_t first = 0;
  graspspan_status s;
  char label[128];
  if (passes == NULL || closures == NULL) {
    CHECK(false, n);
    free(passes);
    free(closures);
    return;
  }
  s = LIB(graspspan_filter_batch_indexed(g, n, passes, &first));
  snprintf(label, sizeof label, "%s: graspspan_filter_batch_indexed", what);
  check_batch(label, want, n, s, first, passes, NULL);
  s = LIB(graspspan_force_closure_batch(g, n, closures, &first));
  snprintf(label, sizeof label, "%s: graspspan_force_closure_batch", what);
  check_batch(label, want, n, s, first, NULL, closures);
  /* The original batch call answers the same, without the index. */
  CHECK(LIB(graspspan_filter_batch(g, n, passes)) == want->status, n);
#if defined(GRASPSPAN_PARALLEL)
  {
    static const size_t threads[] = {0, 1, 2, 3, 8};
    size_t t;
    for (t = 0; t < sizeof threads / sizeof threads[0]; t++) {
      memset(passes, 0, n * sizeof *passes);
      memset(closures, 0x5a, n * sizeof *closures);
      if (threads[t] <= 1) {
        s = LIB(graspspan_filter_batch_parallel(g, n, passes, threads[t], &first));
      } else {
        s = LIB_THREADS(graspspan_filter_batch_parallel(g, n, passes, threads[t], &first));
      }
      snprintf(label, sizeof label, "%s: graspspan_filter_batch_parallel, %zu threads", what, threads[t]);
      check_batch(label, want, n, s, first, passes, NULL);
      if (threads[t] <= 1) {
        s = LIB(graspspan_force_closure_batch_parallel(g, n, closures, threads[t], &first));
      } else {
        s = LIB_THREADS(graspspan_force_closure_batch_parallel(g, n, closures, threads[t], &first));
      }
      snprintf(label, sizeof label, "%s: graspspan_force_closure_batch_parallel, %zu threads", what,
               threads[t]);
      check_batch(label, want, n, s, first, NULL, closures);
    }
  }
#endif
  free(passes);
  free(closures);
}

static void run_strided_batches(const char *what, const graspspan_strided_grasps *layout, size_t n,
                                const batch_answers *want) {
  bool *passes = (bool *)malloc(n * sizeof *passes + 1);
  graspspan_closure *closures = (graspspan_closure *)malloc(n * sizeof *closures + 1);
  size_t first = 0;
  graspspan_status s;
  char label[128];
  if (passes == NULL || closures == NULL) {
    CHECK(false, n);
    free(passes);
    free(closures);
    return;
  }
  s = LIB(graspspan_filter_batch_strided(layout, n, passes, &first));
  snprintf(label, sizeof label, "%s: graspspan_filter_batch_strided", what);
  check_batch(label, want, n, s, first, passes, NULL);
  s = LIB(graspspan_force_closure_batch_strided(layout, n, closures, &first));
  snprintf(label, sizeof label, "%s: graspspan_force_closure_batch_strided", what);
  check_batch(label, want, n, s, first, NULL, closures);
  free(passes);
  free(closures);
}

/* A struct-of-arrays copy: all x, then all y, then all z of the 4n
 * contacts (positions and normals), and mu as n rows of 4. */
typedef struct soa {
  float *position; /* 3 blocks of 4n */
  float *normal;   /* 3 blocks of 4n */
  float *mu;       /* n x 4 */
} soa;

static bool soa_of(const graspspan_grasp *g, size_t n, soa *s) {
  size_t i;
  int k;
  s->position = (float *)malloc(12 * n * sizeof(float) + 4);
  s->normal = (float *)malloc(12 * n * sizeof(float) + 4);
  s->mu = (float *)malloc(4 * n * sizeof(float) + 4);
  if (s->position == NULL || s->normal == NULL || s->mu == NULL) {
    return false;
  }
  for (i = 0; i < n; i++) {
    for (k = 0; k < 4; k++) {
      const graspspan_contact *c = &g[i].contacts[k];
      const size_t col = 4 * i + (size_t)k;
      s->position[col] = c->position.x;
      s->position[4 * n + col] = c->position.y;
      s->position[8 * n + col] = c->position.z;
      s->normal[col] = c->normal.x;
      s->normal[4 * n + col] = c->normal.y;
      s->normal[8 * n + col] = c->normal.z;
      s->mu[col] = c->mu;
    }
  }
  return true;
}

static graspspan_strided_grasps soa_layout(const soa *s, size_t n) {
  graspspan_strided_grasps l;
  l.positions.base = s->position;
  l.positions.grasp_stride = 4 * sizeof(float);
  l.positions.contact_stride = sizeof(float);
  l.positions.component_stride = 4 * n * sizeof(float);
  l.normals = l.positions;
  l.normals.base = s->normal;
  l.mu.base = s->mu;
  l.mu.grasp_stride = 4 * sizeof(float);
  l.mu.contact_stride = sizeof(float);
  return l;
}

/* A padded vertex buffer (Embree style): per contact
 * {px, py, pz, pad, nx, ny, nz, mu}, 32 bytes. */
static float *vertex_buffer_of(const graspspan_grasp *g, size_t n) {
  float *b = (float *)malloc(32 * n * sizeof(float) + 4);
  size_t i;
  int k;
  if (b == NULL) {
    return NULL;
  }
  for (i = 0; i < n; i++) {
    for (k = 0; k < 4; k++) {
      const graspspan_contact *c = &g[i].contacts[k];
      float *v = b + 8 * (4 * i + (size_t)k);
      v[0] = c->position.x;
      v[1] = c->position.y;
      v[2] = c->position.z;
      v[3] = NAN; /* padding: must never be read */
      v[4] = c->normal.x;
      v[5] = c->normal.y;
      v[6] = c->normal.z;
      v[7] = c->mu;
    }
  }
  return b;
}

static graspspan_strided_grasps vertex_layout(const float *b) {
  graspspan_strided_grasps l;
  l.positions.base = b;
  l.positions.grasp_stride = 4 * 32;
  l.positions.contact_stride = 32;
  l.positions.component_stride = sizeof(float);
  l.normals = l.positions;
  l.normals.base = b + 4;
  l.mu.base = b + 7;
  l.mu.grasp_stride = 4 * 32;
  l.mu.contact_stride = 32;
  return l;
}

/* The array of graspspan_grasp itself, seen through a layout. */
static graspspan_strided_grasps aos_layout(const graspspan_grasp *g) {
  graspspan_strided_grasps l;
  l.positions.base = &g[0].contacts[0].position.x;
  l.positions.grasp_stride = sizeof(graspspan_grasp);
  l.positions.contact_stride = sizeof(graspspan_contact);
  l.positions.component_stride = sizeof(float);
  l.normals = l.positions;
  l.normals.base = &g[0].contacts[0].normal.x;
  l.mu.base = &g[0].contacts[0].mu;
  l.mu.grasp_stride = sizeof(graspspan_grasp);
  l.mu.contact_stride = sizeof(graspspan_contact);
  return l;
}

/* Every batch on one set of grasps, in every layout. */
static void test_batches_on(const char *what, const graspspan_grasp *g, size_t n) {
  batch_answers want;
  soa s;
  float *vb;
  graspspan_strided_grasps l;
  char label[96];
  if (!single_answers(g, n, &want) || !soa_of(g, n, &s)) {
    CHECK(false, n);
    return;
  }
  run_array_batches(what, g, n, &want);
  l = soa_layout(&s, n);
  snprintf(label, sizeof label, "%s, struct-of-arrays", what);
  run_strided_batches(label, &l, n, &want);
  l = aos_layout(g);
  snprintf(label, sizeof label, "%s, graspspan_grasp array", what);
  run_strided_batches(label, &l, n, &want);
  vb = vertex_buffer_of(g, n);
  CHECK(vb != NULL, n);
  if (vb != NULL) {
    l = vertex_layout(vb);
    snprintf(label, sizeof label, "%s, padded vertex buffer", what);
    run_strided_batches(label, &l, n, &want);
  }
  /* N x 4 x 3 arrays: the struct-of-arrays' transposes. */
  {
    float(*p)[4][3] = (float(*)[4][3])malloc(n * sizeof *p + 4);
    float(*q)[4][3] = (float(*)[4][3])malloc(n * sizeof *q + 4);
    size_t i;
    int k;
    CHECK(p != NULL && q != NULL, n);
    if (p != NULL && q != NULL) {
      for (i = 0; i < n; i++) {
        for (k = 0; k < 4; k++) {
          const graspspan_contact *c = &g[i].contacts[k];
          p[i][k][0] = c->position.x;
          p[i][k][1] = c->position.y;
          p[i][k][2] = c->position.z;
          q[i][k][0] = c->normal.x;
          q[i][k][1] = c->normal.y;
          q[i][k][2] = c->normal.z;
        }
      }
      l = soa_layout(&s, n);
      l.positions.base = &p[0][0][0];
      l.positions.grasp_stride = sizeof p[0];
      l.positions.contact_stride = sizeof p[0][0];
      l.positions.component_stride = sizeof(float);
      l.normals = l.positions;
      l.normals.base = &q[0][0][0];
      snprintf(label, sizeof label, "%s, N x 4 x 3 arrays", what);
      run_strided_batches(label, &l, n, &want);
    }
    free(p);
    free(q);
  }
  free(vb);
  free(s.position);
  free(s.normal);
  free(s.mu);
  free_answers(&want);
}

/* Bad grasps mixed into good ones at several places: the index of the
 * first, whatever layout or thread count. */
static void test_batches_with_bad(const graspspan_grasp *good, size_t ngood, const graspspan_grasp *bad,
                                  size_t nbad) {
  const size_t n = 64;
  graspspan_grasp *g = (graspspan_grasp *)malloc(n * sizeof *g);
  static const size_t places[] = {0, 1, 31, 32, 63};
  size_t p;
  size_t i;
  if (g == NULL || ngood < n || nbad < 3) {
    CHECK(false, ngood);
    free(g);
    return;
  }
  for (p = 0; p < sizeof places / sizeof places[0]; p++) {
    char what[64];
    memcpy(g, good, n * sizeof *g);
    g[places[p]] = bad[p % nbad];
    if (places[p] + 7 < n) {
      g[places[p] + 7] = bad[(p + 1) % nbad];
    }
    g[n - 1 - (places[p] == n - 1)] = bad[(p + 2) % nbad];
    snprintf(what, sizeof what, "bad grasp at %zu", places[p]);
    test_batches_on(what, g, n);
  }
  /* The whole bad set: every grasp refused. */
  test_batches_on("bad.txt", bad, nbad);
  {
    graspspan_closure *c = (graspspan_closure *)malloc(nbad * sizeof *c);
    size_t first = 0;
    CHECK(c != NULL, nbad);
    if (c != NULL) {
      memset(c, 0x5a, nbad * sizeof *c);
      CHECK(LIB(graspspan_force_closure_batch(bad, nbad, c, &first)) == expected_status(&bad[0]) && first == 0,
            0);
      for (i = 0; i < nbad; i++) {
        /* Refused: undecided, with no certificate and no witness. */
        CHECK(closure_refused(&c[i]), i + 1);
      }
    }
    free(c);
  }
  free(g);
}

/* NULL arguments, empty batches, sizes that overflow and bad layouts:
 * refused, nothing written. */
static void test_batch_arguments(void) {
  graspspan_grasp g[2];
  bool passes[2] = {true, true};
  graspspan_closure closures[2];
  graspspan_closure untouched[2];
  size_t first = 77;
  graspspan_strided_grasps good;
  graspspan_strided_grasps l;
  float buffer[64];
  int e;
  g[0] = tetrahedron_grasp();
  g[1] = g[0];
  good = aos_layout(g);
  memset(closures, 0x5a, sizeof closures);
  memcpy(untouched, closures, sizeof closures);
  CHECK(LIB(graspspan_filter_batch_indexed(NULL, 2, passes, &first)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch_indexed(g, 2, NULL, &first)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch_indexed(g, 2, passes, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch_indexed(NULL, 0, NULL, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_force_closure_batch(NULL, 2, closures, &first)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_force_closure_batch(g, 2, NULL, &first)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_force_closure_batch(g, 2, closures, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch_strided(NULL, 2, passes, &first)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch_strided(&good, 2, NULL, &first)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch_strided(&good, 2, passes, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_force_closure_batch_strided(NULL, 2, closures, &first)) == GRASPSPAN_STATUS_NULL_POINTER,
        0);
  CHECK(LIB(graspspan_force_closure_batch_strided(&good, 2, NULL, &first)) == GRASPSPAN_STATUS_NULL_POINTER,
        0);
  CHECK(LIB(graspspan_force_closure_batch_strided(&good, 2, closures, NULL)) == GRASPSPAN_STATUS_NULL_POINTER,
        0);
#if defined(GRASPSPAN_PARALLEL)
  CHECK(LIB(graspspan_filter_batch_parallel(NULL, 2, passes, 2, &first)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch_parallel(g, 2, NULL, 2, &first)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_filter_batch_parallel(g, 2, passes, 2, NULL)) == GRASPSPAN_STATUS_NULL_POINTER, 0);
  CHECK(LIB(graspspan_force_closure_batch_parallel(NULL, 2, closures, 2, &first)) ==
            GRASPSPAN_STATUS_NULL_POINTER,
        0);
  CHECK(LIB(graspspan_force_closure_batch_parallel(g, 2, NULL, 2, &first)) == GRASPSPAN_STATUS_NULL_POINTER,
        0);
  CHECK(LIB(graspspan_force_closure_batch_parallel(g, 2, closures, 2, NULL)) == GRASPSPAN_STATUS_NULL_POINTER,
        0);
  CHECK(LIB(graspspan_filter_batch_parallel(g, SIZE_MAX, passes, 2, &first)) ==
            GRASPSPAN_STATUS_INVALID_ARGUMENT,
        0);
#endif
  CHECK(LIB(graspspan_filter_batch_indexed(g, SIZE_MAX, passes, &first)) == GRASPSPAN_STATUS_INVALID_ARGUMENT, 0);
  CHECK(LIB(graspspan_force_closure_batch(g, SIZE_MAX / 8, closures, &first)) ==
            GRASPSPAN_STATUS_INVALID_ARGUMENT,
        0);
  /* Each array of a layout: NULL, misaligned, a stride that is not a
   * multiple of sizeof(float), a last address past the address space. */
  for (e = 0; e < 12; e++) {
    const graspspan_status want = e < 3 ? GRASPSPAN_STATUS_NULL_POINTER : GRASPSPAN_STATUS_INVALID_ARGUMENT;
    l = good;
    switch (e) {
      case 0: l.positions.base = NULL; break;
      case 1: l.normals.base = NULL; break;
      case 2: l.mu.base = NULL; break;
      case 3: l.positions.base = (const float *)((const char *)good.positions.base + 1); break;
      case 4: l.normals.base = (const float *)((const char *)good.normals.base + 2); break;
      case 5: l.mu.base = (const float *)((const char *)good.mu.base + 3); break;
      case 6: l.positions.grasp_stride = 2; break;
      case 7: l.normals.contact_stride = 13; break;
      case 8: l.positions.component_stride = 6; break;
      case 9: l.mu.contact_stride = 1; break;
      case 10: l.normals.grasp_stride = SIZE_MAX / 4 * 4; break;
      default: l.mu.grasp_stride = (SIZE_MAX / 2) / 4 * 4; break;
    }
    CHECK(LIB(graspspan_filter_batch_strided(&l, 2, passes, &first)) == want, e);
    CHECK(LIB(graspspan_force_closure_batch_strided(&l, 2, closures, &first)) == want, e);
  }
  CHECK(first == 77 && passes[0] && passes[1] && memcmp(closures, untouched, sizeof closures) == 0, 0);
  /* A misaligned layout struct. */
  memset(buffer, 0, sizeof buffer);
  CHECK(LIB(graspspan_filter_batch_strided((const graspspan_strided_grasps *)(const void *)((char *)buffer + 2),
                                           2, passes, &first)) == GRASPSPAN_STATUS_INVALID_ARGUMENT,
        0);
  /* Empty batches: OK, index 0; arrays and bases may be NULL. */
  l = good;
  l.positions.base = NULL;
  l.normals.base = NULL;
  l.mu.base = NULL;
  CHECK(LIB(graspspan_filter_batch_indexed(NULL, 0, NULL, &first)) == GRASPSPAN_STATUS_OK && first == 0, 0);
  first = 77;
  CHECK(LIB(graspspan_force_closure_batch(NULL, 0, NULL, &first)) == GRASPSPAN_STATUS_OK && first == 0, 0);
  first = 77;
  CHECK(LIB(graspspan_filter_batch_strided(&l, 0, NULL, &first)) == GRASPSPAN_STATUS_OK && first == 0, 0);
  first = 77;
  CHECK(LIB(graspspan_force_closure_batch_strided(&l, 0, NULL, &first)) == GRASPSPAN_STATUS_OK && first == 0, 0);
  /* Stride 0: one value for every grasp and contact (mu = 0.5 here). */
  {
    const float half = 0.5f;
    bool b = false;
    l = good;
    l.mu.base = &half;
    l.mu.grasp_stride = 0;
    l.mu.contact_stride = 0;
    CHECK(LIB(graspspan_filter_batch_strided(&l, 2, passes, &first)) == GRASPSPAN_STATUS_OK && first == 2, 0);
    CHECK(LIB(graspspan_filter(&g[0], &b)) == GRASPSPAN_STATUS_OK && passes[0] == b && passes[1] == b, 0);
  }
}

int main(int argc, char **argv) {
  graspspan_grasp *grasps = NULL;
  graspspan_grasp *bad = NULL;
  labels *l = NULL;
  size_t n, nl, nbad;
  char *path;
  unsigned long before;
  void *probe;
  if (argc != 2) {
    fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  /* The counter must see allocations, or "no allocation" proves nothing. */
  before = alloc_calls();
  probe = malloc(16);
  CHECK(!alloc_counting() || alloc_calls() > before, 0);
  free(probe);

  path = path_join(argv[1], "grasps.txt");
  n = path != NULL ? read_grasps(path, &grasps) : 0;
  free(path);
  path = path_join(argv[1], "labels.txt");
  nl = path != NULL ? read_labels(path, &l) : 0;
  free(path);
  path = path_join(argv[1], "bad.txt");
  nbad = path != NULL ? read_grasps(path, &bad) : 0;
  free(path);
  CHECK(n == 2800 && nl == n && nbad == 92, 0);

  test_version_and_layout();
  test_status_strings();
  test_quality();
  test_null_and_counts();
  if (bad != NULL) {
    test_bad(bad, nbad);
  }
  if (grasps != NULL && l != NULL && nl == n) {
    test_reference(grasps, l, n);
    test_verifiers_reference(grasps, n);
    test_batches_on("grasps.txt", grasps, n);
    test_witnesses_reference(grasps, l, n);
  }
  if (bad != NULL) {
    test_verifiers_refuse(bad, nbad);
    test_witness_arguments(bad, nbad);
  }
  if (grasps != NULL && bad != NULL) {
    test_batches_with_bad(grasps, n, bad, nbad);
  }
  test_batch_arguments();
  test_closure_proof();
  free(grasps);
  free(bad);
  free(l);
  printf("%s\n", alloc_counting() ? "allocation counting: on" : "allocation counting: off");
  printf("%lu passed, %lu failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
