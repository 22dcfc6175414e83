// See qhull_peer.hpp. Options: "qhull Qt" — qhull's default handling of
// precision in 6-d (pre-merging of nearly coplanar facets, 'Qx'), with the
// merged facets triangulated. Not "QJ": joggling perturbs the input points
// (and raises the joggle, up to large factors, until no precision problem
// remains), so the hull that is tested is not the hull of the primitive
// wrenches and an origin on or near a flat or thin hull gets an arbitrary
// side; that defeats a containment test whose point is to decide on which
// side of a facet the origin lies. Merging keeps the input exact: merged
// facets stay within qhull's merge tolerance (about 1e-13 here) of the
// points, far below the 1e-9 offset threshold, and a hull that has no 6-d
// interior (coplanar contacts, mu = 0, ...) is an error exit
// (QH6154 "initial simplex is flat", exit code 2), which is the right
// answer: such wrenches do not positively span R^6.
#include "qhull_peer.hpp"

#include <cmath>
#include <cstring>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace harness {

static_assert(qh_ERRsingular == QhullAnswer::kFlat, "qhull's exit code for flat input");

namespace {

struct D3 {
  double x, y, z;
};
D3 of(const graspspan_vec3& v) { return {v.x, v.y, v.z}; }
D3 add(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 sub(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 mul(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
D3 unit(D3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0.0 ? mul(a, 1.0 / n) : a;
}

/// The library's tangent basis of unit n (src/closure/baseline.rs): the
/// coordinate axis with the smallest |component| crossed with n.
void tangent_basis(D3 n, D3& a, D3& b) {
  const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  D3 pick = ax <= ay && ax <= az ? D3{1, 0, 0} : (ay <= az ? D3{0, 1, 0} : D3{0, 0, 1});
  a = unit(cross(n, pick));
  b = cross(n, a);
}

}  // namespace

QhullPeer::QhullPeer(const char* options)
    : sink_(std::fopen("/dev/null", "w")), options_(options, options + std::strlen(options) + 1) {
  // The headers and the shared library must agree on qhull's structs.
  QHULL_LIB_CHECK
}

QhullPeer::~QhullPeer() {
  if (sink_ != nullptr) std::fclose(sink_);
}

void QhullPeer::build_wrenches(const graspspan_grasp& grasp, int sides) {
  D3 c{0, 0, 0};
  for (const graspspan_contact& k : grasp.contacts) c = add(c, mul(of(k.position), 0.25));
  double radius = 0.0;
  for (const graspspan_contact& k : grasp.contacts) {
    const D3 r = sub(of(k.position), c);
    radius = std::fmax(radius, std::sqrt(dot(r, r)));
  }
  const double inv_radius = radius > 0.0 ? 1.0 / radius : 1.0;
  points_.clear();
  for (const graspspan_contact& k : grasp.contacts) {
    const D3 n = unit(of(k.normal));
    const double mu = k.mu;
    const double cos_t = 1.0 / std::sqrt(1.0 + mu * mu), sin_t = mu * cos_t;
    D3 a, b;
    tangent_basis(n, a, b);
    const D3 lever = mul(sub(of(k.position), c), inv_radius);
    for (int e = 0; e < sides; ++e) {
      const double phi = 2.0 * 3.14159265358979323846 * e / sides;
      const D3 f = add(mul(n, cos_t), mul(add(mul(a, std::cos(phi)), mul(b, std::sin(phi))), sin_t));
      const D3 t = cross(lever, f);
      const double w[6] = {f.x, f.y, f.z, t.x, t.y, t.z};
      points_.insert(points_.end(), w, w + 6);
    }
  }
}

QhullAnswer QhullPeer::test(const graspspan_grasp& grasp, int sides) {
  build_wrenches(grasp, sides);
  QhullAnswer answer;
  qhT context;
  qhT* qh = &context;
  qh_zero(qh, sink_);
  answer.exitcode = qh_new_qhull(qh, 6, 4 * sides, points_.data(), False, options_.data(), nullptr, sink_);
  if (answer.exitcode == 0) {
    double largest = -HUGE_VAL;
    facetT* facet;
    FORALLfacets {
      largest = std::fmax(largest, facet->offset);
      ++answer.facets;
    }
    answer.margin = -largest;
    answer.force_closure = largest < -kOffset;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return answer;
}

}  // namespace harness
