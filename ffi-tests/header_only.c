/* graspspan.h must compile first in a translation unit, as C99. */
#include <graspspan.h>

/* The names of the contract, used once. */
graspspan_status header_only_c(const graspspan_grasp *g, graspspan_report *r);
graspspan_status header_only_c(const graspspan_grasp *g, graspspan_report *r) {
  enum graspspan_status ok = GRASPSPAN_STATUS_OK;
  return g != NULL ? graspspan_filter_report(g, r) : ok;
}
