/* One C program with two Rust static libraries: libgraspspan_nostd.a and a
 * second one that carries Rust's std (other_rust/lib.rs). It must link
 * without duplicate symbols and both must work. Prints "N passed, M failed". */
#include <stdio.h>
#include <string.h>

#include <graspspan.h>

int other_rust_sum(int a, int b, char *out, size_t len);

int main(void) {
  static const float p[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  graspspan_grasp g;
  graspspan_closure c;
  char text[32];
  int k;
  int passed = 0;
  int failed = 0;
  for (k = 0; k < 4; k++) {
    g.contacts[k].position.x = p[k][0];
    g.contacts[k].position.y = p[k][1];
    g.contacts[k].position.z = p[k][2];
    g.contacts[k].normal.x = -p[k][0];
    g.contacts[k].normal.y = -p[k][1];
    g.contacts[k].normal.z = -p[k][2];
    g.contacts[k].mu = 0.5f;
  }
  /* The tetrahedron grasp with mu = 0.5 is force closure (tests/capi.rs). */
  if (graspspan_force_closure(&g, &c) == GRASPSPAN_STATUS_OK && c.force_closure) {
    passed++;
  } else {
    failed++;
  }
  if (other_rust_sum(40, 2, text, sizeof text) == 6 && strcmp(text, "sum=42") == 0) {
    passed++;
  } else {
    failed++;
  }
  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
