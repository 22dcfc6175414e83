// Independent re-check of the library's certificates in long double, from
// the f32 inputs and the f32 certificate, with the published relative slack
// of 1e-5 (the filter's force and torque certificates and the complete
// test's wrench certificates). Nothing here calls the
// library: it is the harnesses' own reading of the contract in graspspan.h.
#ifndef GRASPSPAN_HARNESS_CERTCHECK_HPP
#define GRASPSPAN_HARNESS_CERTCHECK_HPP

#include <cmath>

#include "graspspan.h"

namespace certcheck {

using Real = long double;

/// The published relative slack.
constexpr Real kSlack = 1e-5L;

struct V {
  Real x, y, z;
};
inline V of(const graspspan_vec3& v) { return {v.x, v.y, v.z}; }
inline V operator+(const V& a, const V& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V operator-(const V& a, const V& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V scale(const V& a, Real s) { return {a.x * s, a.y * s, a.z * s}; }
inline Real dot(const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V cross(const V& a, const V& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Real norm(const V& a) { return std::sqrt(dot(a, a)); }
inline bool is_zero(const graspspan_vec3& v) { return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f; }

/// The unit inward normal and sin θ = mu/√(1+mu²) of a contact.
struct Cone {
  V axis;
  Real sin_half_angle;
};
inline Cone cone_of(const graspspan_contact& c) {
  const V n = of(c.normal);
  const Real mu = c.mu;
  return {scale(n, 1.0L / norm(n)), mu / std::sqrt(1.0L + mu * mu)};
}

/// Does u lie in the dual of the cone, up to `allowance`: u·n̂ >= |u| sin θ − allowance?
inline bool dual_admits(const Cone& cone, const V& u, Real allowance) {
  return dot(u, cone.axis) >= norm(u) * cone.sin_half_angle - allowance;
}

/// Force certificate: v ≠ 0 and v·n̂_i >= |v| sin θ_i − 1e-5|v| for every contact.
inline bool force_certificate_ok(const graspspan_grasp& g, const graspspan_vec3& v32) {
  const V v = of(v32);
  const Real vn = norm(v);
  if (!(vn > 0.0L) || !std::isfinite(vn)) return false;
  for (const graspspan_contact& c : g.contacts) {
    if (!dual_admits(cone_of(c), v, kSlack * vn)) return false;
  }
  return true;
}

/// Torque certificate about origin o: v ≠ 0 and u_i = v × (p_i − o) has
/// u_i·n̂_i >= |u_i| sin θ_i − 1e-5|v||p_i − o| for every contact.
inline bool torque_certificate_ok(const graspspan_grasp& g, const graspspan_vec3& origin,
                                  const graspspan_vec3& v32) {
  const V v = of(v32);
  const Real vn = norm(v);
  if (!(vn > 0.0L) || !std::isfinite(vn)) return false;
  for (const graspspan_contact& c : g.contacts) {
    const V r = of(c.position) - of(origin);
    if (!dual_admits(cone_of(c), cross(v, r), kSlack * vn * norm(r))) return false;
  }
  return true;
}

/// Wrench certificate (force, torque) about origin: not both zero and
/// g_i = force + torque × (p_i − origin) has
/// g_i·n̂_i >= |g_i| sin θ_i − 1e-5(|force| + |torque||p_i − origin|).
inline bool closure_certificate_ok(const graspspan_grasp& g, const graspspan_closure& c) {
  const V f = of(c.certificate_force), t = of(c.certificate_torque), o = of(c.certificate_origin);
  const Real fn = norm(f), tn = norm(t);
  if (!(fn + tn > 0.0L) || !std::isfinite(fn + tn)) return false;
  for (const graspspan_contact& k : g.contacts) {
    const V r = of(k.position) - o;
    const V gi = f + cross(t, r);
    if (!dual_admits(cone_of(k), gi, kSlack * (fn + tn * norm(r)))) return false;
  }
  return true;
}

/// Number of certificates of a filter report that fail: every "does not
/// span" must carry a verifying certificate, every "spans" a zero one, and
/// `passes` must be the conjunction of the five answers.
inline int report_failures(const graspspan_grasp& g, const graspspan_report& r, int& checked) {
  int bad = 0;
  bool all = r.forces_span;
  ++checked;
  if (r.forces_span ? !is_zero(r.force_certificate) : !force_certificate_ok(g, r.force_certificate)) ++bad;
  for (int k = 0; k < 4; ++k) {
    all = all && r.torques_span[k];
    const graspspan_vec3& v = r.torque_certificates[k];
    ++checked;
    if (r.torques_span[k] ? !is_zero(v) : !torque_certificate_ok(g, g.contacts[k].position, v)) ++bad;
  }
  if (all != r.passes) ++bad;
  return bad;
}

/// 1 when a complete-test answer is inconsistent: "not force closure"
/// without a verifying certificate, or "force closure" with a non-zero one.
inline int closure_failures(const graspspan_grasp& g, const graspspan_closure& c) {
  if (c.force_closure) {
    return is_zero(c.certificate_force) && is_zero(c.certificate_torque) && is_zero(c.certificate_origin) ? 0 : 1;
  }
  return closure_certificate_ok(g, c) ? 0 : 1;
}


/// How far the primitive wrenches of the m-sided inscribed pyramids (the
/// qhull peer's points: edge k of contact i is cos θ n̂ + sin θ (cos φ_k a +
/// sin φ_k b), φ_k = 2πk/m, a = unit(n̂ × e) for the axis e of n̂'s smallest
/// |component|, b = n̂ × a; torque (p_i − c) × f / R about the centroid c,
/// R the largest |p_i − c|) reach to the negative side of the hyperplane
/// through the origin that the certificate (force, torque, origin) defines:
/// δ = max(0, −min_k ĥ·w_k) with ĥ the unit normal of
/// h = (force + torque × (c − origin), R torque), because
/// force·f + torque·((p − origin) × f) = h·(f, (p − c) × f / R). If δ is
/// below the peer's 1e-9, the hull of the w_k lies in {ĥ·w >= −δ}, so the
/// origin is at most δ inside it and the peer cannot answer force closure.
/// Re-derived here in long double from the f32 inputs; returns +inf for a
/// zero or non-finite normal.
inline Real pyramid_separation(const graspspan_grasp& g, const V& force, const V& torque, const V& origin, int sides) {
  V c{0, 0, 0};
  for (const graspspan_contact& k : g.contacts) c = c + scale(of(k.position), 0.25L);
  Real radius = 0;
  for (const graspspan_contact& k : g.contacts) radius = std::fmax(radius, norm(of(k.position) - c));
  const Real inv_radius = radius > 0 ? 1.0L / radius : 1.0L;
  const V hf = force + cross(torque, c - origin);
  const V ht = scale(torque, radius > 0 ? radius : 1.0L);
  const Real hn = std::sqrt(dot(hf, hf) + dot(ht, ht));
  if (!(hn > 0) || !std::isfinite(hn)) return HUGE_VALL;
  Real lowest = 0;
  for (const graspspan_contact& k : g.contacts) {
    const V n = scale(of(k.normal), 1.0L / norm(of(k.normal)));
    const Real mu = k.mu, cos_t = 1.0L / std::sqrt(1.0L + mu * mu), sin_t = mu * cos_t;
    const Real ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
    const V pick = ax <= ay && ax <= az ? V{1, 0, 0} : (ay <= az ? V{0, 1, 0} : V{0, 0, 1});
    V a = cross(n, pick);
    a = scale(a, 1.0L / norm(a));
    const V b = cross(n, a);
    const V lever = scale(of(k.position) - c, inv_radius);
    for (int e = 0; e < sides; ++e) {
      const Real phi = 2.0L * 3.141592653589793238462643383279502884L * e / sides;
      const V f = scale(n, cos_t) + scale(scale(a, std::cos(phi)) + scale(b, std::sin(phi)), sin_t);
      lowest = std::fmin(lowest, (dot(hf, f) + dot(ht, cross(lever, f))) / hn);
    }
  }
  return -lowest;
}

/// The smallest pyramid_separation over the certificates the library gave
/// for a rejected grasp: the filter report's force certificate (force v),
/// torque certificates about p_k (torque v, origin p_k) and the complete
/// test's wrench certificate. +inf when there is none.
inline Real best_pyramid_separation(const graspspan_grasp& g, const graspspan_report& r, const graspspan_closure& c,
                                    int sides) {
  const V zero{0, 0, 0};
  Real best = HUGE_VALL;
  if (!r.forces_span) best = std::fmin(best, pyramid_separation(g, of(r.force_certificate), zero, zero, sides));
  for (int k = 0; k < 4; ++k) {
    if (!r.torques_span[k]) {
      best = std::fmin(best, pyramid_separation(g, zero, of(r.torque_certificates[k]), of(g.contacts[k].position),
                                                sides));
    }
  }
  if (!c.force_closure) {
    best = std::fmin(best, pyramid_separation(g, of(c.certificate_force), of(c.certificate_torque),
                                              of(c.certificate_origin), sides));
  }
  return best;
}

}  // namespace certcheck

#endif  // GRASPSPAN_HARNESS_CERTCHECK_HPP
