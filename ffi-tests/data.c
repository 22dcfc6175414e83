/* See data.h. */
#include "data.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { LINE_MAX_CHARS = 4096 };

static bool parse_grasp(char *line, graspspan_grasp *g) {
  float x[28];
  char *cursor = line;
  int i;
  int k;
  for (i = 0; i < 28; i++) {
    char *end = NULL;
    x[i] = strtof(cursor, &end);
    if (end == cursor) {
      return false;
    }
    cursor = end;
  }
  for (k = 0; k < 4; k++) {
    const float *f = x + 7 * k;
    graspspan_contact *c = &g->contacts[k];
    c->position.x = f[0];
    c->position.y = f[1];
    c->position.z = f[2];
    c->normal.x = f[3];
    c->normal.y = f[4];
    c->normal.z = f[5];
    c->mu = f[6];
  }
  return true;
}

/* Reads one record per line of `path` into a growing array of `size`-byte
   records, each parsed by `parse` (false: the line is refused with
   `complaint`). The count read, with the array in `*out` (NULL and 0 when
   the file cannot be read or a line is refused). */
static size_t read_records(const char *path, size_t size, bool (*parse)(char *, void *),
                           const char *complaint, void **out) {
  char line[LINE_MAX_CHARS];
  size_t n = 0;
  size_t cap = 64;
  char *all = (char *)malloc(cap * size);
  FILE *f = fopen(path, "r");
  *out = NULL;
  if (f == NULL || all == NULL) {
    fprintf(stderr, "cannot read %s\n", path);
    free(all);
    if (f != NULL) {
      fclose(f);
    }
    return 0;
  }
  while (fgets(line, sizeof line, f) != NULL) {
    if (n == cap) {
      char *bigger;
      cap *= 2;
      bigger = (char *)realloc(all, cap * size);
      if (bigger == NULL) {
        break;
      }
      all = bigger;
    }
    if (!parse(line, all + n * size)) {
      fprintf(stderr, "%s:%lu: %s\n", path, (unsigned long)(n + 1), complaint);
      free(all);
      fclose(f);
      return 0;
    }
    n++;
  }
  fclose(f);
  *out = all;
  return n;
}

static bool parse_grasp_record(char *line, void *record) {
  return parse_grasp(line, (graspspan_grasp *)record);
}

size_t read_grasps(const char *path, graspspan_grasp **out) {
  void *all;
  size_t n = read_records(path, sizeof **out, parse_grasp_record, "not 28 numbers", &all);
  *out = (graspspan_grasp *)all;
  return n;
}

static bool parse_labels(char *line, void *record) {
  char family[256];
  labels *l = (labels *)record;
  return sscanf(line, "%255s %d %d %d %d %d %d", family, &l->force, &l->torques[0],
                &l->torques[1], &l->torques[2], &l->torques[3], &l->closure) == 7;
}

size_t read_labels(const char *path, labels **out) {
  void *all;
  size_t n = read_records(path, sizeof **out, parse_labels, "bad label line", &all);
  *out = (labels *)all;
  return n;
}

bool label_agrees(int label, bool answer) { return label == 2 || (label == 1) == answer; }

typedef struct d3 {
  double x, y, z;
} d3;

static d3 d(graspspan_vec3 v) {
  d3 r;
  r.x = v.x;
  r.y = v.y;
  r.z = v.z;
  return r;
}
static double dot(d3 a, d3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static double norm(d3 a) { return sqrt(dot(a, a)); }
static d3 sub(d3 a, d3 b) {
  d3 r;
  r.x = a.x - b.x;
  r.y = a.y - b.y;
  r.z = a.z - b.z;
  return r;
}
static d3 add(d3 a, d3 b) {
  d3 r;
  r.x = a.x + b.x;
  r.y = a.y + b.y;
  r.z = a.z + b.z;
  return r;
}
static d3 cross(d3 a, d3 b) {
  d3 r;
  r.x = a.y * b.z - a.z * b.y;
  r.y = a.z * b.x - a.x * b.z;
  r.z = a.x * b.y - a.y * b.x;
  return r;
}
static double sin_half_angle(float mu) {
  double m = mu;
  return m / sqrt(1.0 + m * m);
}

static const double SLACK = 1e-5;

bool force_certificate_ok(const graspspan_contact *c, size_t count, graspspan_vec3 v) {
  d3 dv = d(v);
  double vn = norm(dv);
  size_t i;
  if (!(vn > 0.0)) {
    return false;
  }
  for (i = 0; i < count; i++) {
    d3 n = d(c[i].normal);
    if (!(dot(dv, n) >= norm(n) * vn * (sin_half_angle(c[i].mu) - SLACK))) {
      return false;
    }
  }
  return true;
}

bool torque_certificate_ok(const graspspan_contact *c, size_t count, graspspan_vec3 o,
                           graspspan_vec3 v) {
  d3 dv = d(v);
  double vn = norm(dv);
  size_t i;
  if (!(vn > 0.0)) {
    return false;
  }
  for (i = 0; i < count; i++) {
    d3 r = sub(d(c[i].position), d(o));
    d3 u = cross(dv, r);
    d3 n = d(c[i].normal);
    if (!(dot(u, n) >= norm(n) * (norm(u) * sin_half_angle(c[i].mu) - SLACK * vn * norm(r)))) {
      return false;
    }
  }
  return true;
}

bool wrench_certificate_ok(const graspspan_grasp *g, const graspspan_closure *c) {
  d3 f = d(c->certificate_force);
  d3 t = d(c->certificate_torque);
  d3 o = d(c->certificate_origin);
  int i;
  if (!(norm(f) > 0.0 || norm(t) > 0.0)) {
    return false;
  }
  for (i = 0; i < 4; i++) {
    const graspspan_contact *k = &g->contacts[i];
    d3 r = sub(d(k->position), o);
    d3 gi = add(f, cross(t, r));
    d3 n = d(k->normal);
    double slack = SLACK * (norm(f) + norm(t) * norm(r));
    if (!(dot(gi, n) >= norm(n) * (norm(gi) * sin_half_angle(k->mu) - slack))) {
      return false;
    }
  }
  return true;
}

static bool finite3(graspspan_vec3 v) { return isfinite(v.x) && isfinite(v.y) && isfinite(v.z); }

graspspan_status expected_status(const graspspan_grasp *g) {
  int i;
  for (i = 0; i < 4; i++) {
    const graspspan_contact *c = &g->contacts[i];
    const graspspan_vec3 n = c->normal;
    if (!finite3(c->position) || !finite3(n) || !isfinite(c->mu)) {
      return GRASPSPAN_STATUS_NON_FINITE;
    }
    if (n.x == 0.0f && n.y == 0.0f && n.z == 0.0f) {
      return GRASPSPAN_STATUS_ZERO_NORMAL;
    }
    if (c->mu < 0.0f) {
      return GRASPSPAN_STATUS_NEGATIVE_FRICTION;
    }
  }
  return GRASPSPAN_STATUS_OK;
}
