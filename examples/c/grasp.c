/* The whole C user story of graspspan: fill four contacts, run the cheap
 * filter, then the complete force-closure test, and print the certificate.
 *
 * Build against an installed package (scripts/install.sh PREFIX):
 *   CMake:      cmake -S examples/c -B build/example -DCMAKE_PREFIX_PATH=PREFIX
 *               cmake --build build/example && build/example/grasp
 *   pkg-config: export PKG_CONFIG_PATH=PREFIX/lib/pkgconfig
 *               cc -std=c99 examples/c/grasp.c $(pkg-config --cflags --libs graspspan) -o grasp
 *               ./grasp    (shared library: PREFIX/lib must be known to the
 *                           loader, e.g. ldconfig for /usr/local)
 *   static, without Rust's std:
 *               cc -std=c99 examples/c/grasp.c $(pkg-config --cflags --libs graspspan-nostd) -o grasp
 */
#include <stdio.h>

#include <graspspan.h>

static void print_vec(const char *name, graspspan_vec3 v) {
  printf("  %-8s (% .6f, % .6f, % .6f)\n", name, (double)v.x, (double)v.y, (double)v.z);
}

/* Filter, then the complete test; returns 0 unless a call failed. */
static int evaluate(const char *name, const graspspan_grasp *grasp) {
  bool passes = false;
  graspspan_closure closure;
  graspspan_status status = graspspan_filter(grasp, &passes);
  if (status != GRASPSPAN_STATUS_OK) {
    printf("%s: refused: %s\n", name, graspspan_status_str(status));
    return 1;
  }
  printf("%s: filter %s\n", name, passes ? "passes (may be force closure)" : "rejects (not force closure)");
  /* The complete test runs the filter again itself; a planner would call it
   * only for the grasps that passed. */
  status = graspspan_force_closure(grasp, &closure);
  if (status != GRASPSPAN_STATUS_OK) {
    printf("%s: refused: %s\n", name, graspspan_status_str(status));
    return 1;
  }
  if (closure.force_closure) {
    printf("%s: force closure\n", name);
  } else {
    /* For every contact i and force f in its cone:
     * force.f + torque.((p_i - origin) x f) >= 0 : no contact forces can
     * resist the wrench -(force, torque). */
    printf("%s: not force closure; certificate:\n", name);
    print_vec("force", closure.certificate_force);
    print_vec("torque", closure.certificate_torque);
    print_vec("origin", closure.certificate_origin);
  }
  return 0;
}

int main(void) {
  /* Fingertips at the corners of a regular tetrahedron (any length unit),
   * inward normals toward its centre, Coulomb friction 0.5. */
  static const float corner[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  graspspan_grasp grasp;
  graspspan_grasp slippery;
  bool bad_passes;
  graspspan_status bad;
  int k;
  int failures = 0;
  printf("graspspan %s\n", graspspan_version());
  for (k = 0; k < 4; k++) {
    graspspan_contact *c = &grasp.contacts[k];
    c->position.x = corner[k][0];
    c->position.y = corner[k][1];
    c->position.z = corner[k][2];
    c->normal.x = -corner[k][0];
    c->normal.y = -corner[k][1];
    c->normal.z = -corner[k][2];
    c->mu = 0.5f;
  }
  failures += evaluate("tetrahedron, mu = 0.5", &grasp);

  /* The same fingers without friction: four pushes cannot resist every
   * wrench of R^6. */
  slippery = grasp;
  for (k = 0; k < 4; k++) {
    slippery.contacts[k].mu = 0.0f;
  }
  failures += evaluate("tetrahedron, mu = 0", &slippery);

  /* Bad input is an error status, never a crash. */
  slippery.contacts[2].mu = -1.0f;
  bad = graspspan_filter(&slippery, &bad_passes);
  printf("negative friction: %s\n", graspspan_status_str(bad));
  return failures == 0 && bad == GRASPSPAN_STATUS_NEGATIVE_FRICTION ? 0 : 1;
}
