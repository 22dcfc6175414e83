/* C99 test of every entry point of graspspan.h, built against the installed
 * package. Usage: test_c DATA_DIR (the repository's tests/data).
 *
 * - the reference set: every 0/1 label of the five filter tests and of the
 *   complete test, every certificate checked independently (data.c);
 * - every grasp of bad.txt refused by every entry point with the status its
 *   values call for, outputs untouched;
 * - NULL for each pointer argument, count = 0, counts > 4, facets out of
 *   range, non-finite origins, unknown status codes, the version;
 * - in the *_noalloc builds, no library call allocates (alloc_counter.c).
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
  CHECK(sizeof(graspspan_closure) == 40 && sizeof(graspspan_status) == 4, 0);
  CHECK(offsetof(graspspan_report, torques_span) == 1 && offsetof(graspspan_report, passes) == 5, 0);
  CHECK(offsetof(graspspan_report, force_certificate) == 8, 0);
  CHECK(offsetof(graspspan_report, torque_certificates) == 20, 0);
  CHECK(offsetof(graspspan_closure, certificate_force) == 4, 0);
  CHECK(offsetof(graspspan_closure, certificate_origin) == 28, 0);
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
  test_null_and_counts();
  if (bad != NULL) {
    test_bad(bad, nbad);
  }
  if (grasps != NULL && l != NULL && nl == n) {
    test_reference(grasps, l, n);
  }
  free(grasps);
  free(bad);
  free(l);
  printf("%s\n", alloc_counting() ? "allocation counting: on" : "allocation counting: off");
  printf("%lu passed, %lu failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
