// C++17 (and C++20: test_cpp20, where graspspan::Span is std::span) test
// through graspspan.hpp, built against the installed package with -Wall
// -Wextra -Wpedantic -Werror -fno-exceptions -fno-rtti.
// Usage: test_cpp DATA_DIR. Ends with "N passed, M failed".
#include <graspspan.hpp>

#include <array>
#include <bitset>
#include <cmath>
#include <deque>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "data.h"

namespace {

unsigned long passed = 0;
unsigned long failed = 0;

void check(bool ok, const char* what, long item) {
  if (ok) {
    ++passed;
    return;
  }
  ++failed;
  if (failed <= 30) {
    std::fprintf(stderr, "FAIL: %s (item %ld)\n", what, item);
  }
}

#define CHECK(cond, item) check((cond), #cond, static_cast<long>(item))

inline bool same_vec(const graspspan::Vec3& u, const graspspan::Vec3& v) {
  return u.x == v.x && u.y == v.y && u.z == v.z;
}

// Field by field: the padding after force_closure is unspecified.
inline bool same_closure(const graspspan::Closure& a, const graspspan::Closure& b) {
  bool same = a.force_closure == b.force_closure && a.verdict == b.verdict &&
              same_vec(a.certificate_force, b.certificate_force) &&
              same_vec(a.certificate_torque, b.certificate_torque) &&
              same_vec(a.certificate_origin, b.certificate_origin);
  for (int j = 0; j < 7; ++j) {
    same = same && a.witness_contacts[j] == b.witness_contacts[j] &&
           same_vec(a.witness_forces[j], b.witness_forces[j]);
  }
  return same;
}

// The answer a batch gives for an invalid grasp: undecided, no proof.
inline graspspan::Closure refused_slot() {
  graspspan::Closure c{};
  c.verdict = GRASPSPAN_VERDICT_UNDECIDED;
  return c;
}

inline bool no_witness(const graspspan::Closure& c) {
  bool zero = true;
  for (int j = 0; j < 7; ++j) {
    zero = zero && c.witness_contacts[j] == 0 && same_vec(c.witness_forces[j], graspspan::Vec3{0.0f, 0.0f, 0.0f});
  }
  return zero;
}

inline bool no_certificate(const graspspan::Closure& c) {
  const graspspan::Vec3 zero{0.0f, 0.0f, 0.0f};
  return same_vec(c.certificate_force, zero) && same_vec(c.certificate_torque, zero) &&
         same_vec(c.certificate_origin, zero);
}


constexpr graspspan::Vec3 kOrigin{0.0f, 0.0f, 0.0f};

std::vector<graspspan::Grasp> grasps_of(const std::string& path) {
  graspspan_grasp* raw = nullptr;
  const std::size_t n = read_grasps(path.c_str(), &raw);
  std::vector<graspspan::Grasp> out(raw, raw + n);
  std::free(raw);
  return out;
}

std::vector<labels> labels_of(const std::string& path) {
  labels* raw = nullptr;
  const std::size_t n = read_labels(path.c_str(), &raw);
  std::vector<labels> out(raw, raw + n);
  std::free(raw);
  return out;
}

void test_basics() {
  CHECK(std::string(graspspan::version()) == GRASPSPAN_VERSION_STRING, 0);
  CHECK(std::string(graspspan::status_str(GRASPSPAN_STATUS_OK)) != graspspan::status_str(1), 0);
  CHECK(graspspan::status_str(12345) != nullptr, 0);
  CHECK(std::string(graspspan::status_str(12345)) == graspspan::status_str(6), 0);

  std::array<graspspan::Grasp, 2> grasps{};
  std::array<bool, 1> too_short{{true}};
  CHECK(graspspan::filter_batch(grasps, too_short) == GRASPSPAN_STATUS_INVALID_ARGUMENT, 0);
  CHECK(too_short[0], 0);
  CHECK(graspspan::filter_batch({}, {}) == GRASPSPAN_STATUS_OK, 0);

  // A default grasp has zero normals: refused, the value stays zero.
  const auto r = graspspan::filter_report(grasps[0]);
  CHECK(r.status == GRASPSPAN_STATUS_ZERO_NORMAL && !r.ok() && !r.value.passes, 0);
  CHECK(!graspspan::forces_span(graspspan::Span<const graspspan::Contact>()).ok(), 0);
  CHECK(graspspan::force_closure_gjk(grasps[0], 2).status == GRASPSPAN_STATUS_INVALID_ARGUMENT, 0);
  const graspspan::Vec3 nan_origin{std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f};
  graspspan::Contact contacts[2] = {{kOrigin, {0.0f, 0.0f, 1.0f}, 0.5f},
                                    {{1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0.5f}};
  CHECK(graspspan::torques_span(contacts, nan_origin).status == GRASPSPAN_STATUS_NON_FINITE, 0);
  const auto one_line = graspspan::torques_span(contacts, kOrigin);
  CHECK(one_line.ok() && !one_line.value, 0);  // two contacts never span R^3 of torques

  // The grasp quality: fingers on a tetrahedron pressing toward its centre.
  graspspan::Grasp tetra{};
  const float corner[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  for (int i = 0; i < 4; ++i) {
    tetra.contacts[i] = {{corner[i][0], corner[i][1], corner[i][2]},
                         {-corner[i][0], -corner[i][1], -corner[i][2]},
                         0.5f};
  }
  const auto q = graspspan::quality(tetra);
  CHECK(q.ok() && q.value.force_closure && q.value.lower > 0.0f && q.value.lower <= q.value.upper, 0);
  auto config = graspspan::quality_config_default(tetra);
  CHECK(config.ok(), 0);
  config.value.tolerance = 0.0f;
  CHECK(graspspan::quality(tetra, config.value).status == GRASPSPAN_STATUS_INVALID_ARGUMENT, 0);
  CHECK(graspspan::quality(grasps[0]).status == GRASPSPAN_STATUS_ZERO_NORMAL, 0);
}

void test_reference(const std::vector<graspspan::Grasp>& grasps, const std::vector<labels>& l) {
  CHECK(grasps.size() == 2800 && l.size() == grasps.size(), grasps.size());
  if (l.size() != grasps.size()) {
    return;
  }
  // std::vector<bool> is packed, so a plain array.
  std::unique_ptr<bool[]> batch_storage(new bool[grasps.size()]());
  graspspan::Span<bool> batch(batch_storage.get(), grasps.size());
  CHECK(graspspan::filter_batch(graspspan::Span<const graspspan::Grasp>(grasps.data(), grasps.size()),
                                batch) == GRASPSPAN_STATUS_OK,
        0);
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const auto& g = grasps[i];
    const long item = static_cast<long>(i) + 1;
    const auto r = graspspan::filter_report(g);
    CHECK(r.ok() && label_agrees(l[i].force, r.value.forces_span), item);
    for (int k = 0; k < 4; ++k) {
      CHECK(label_agrees(l[i].torques[k], r.value.torques_span[k]), item);
    }
    const auto f = graspspan::forces_span(g.contacts);
    CHECK(f.ok() && f.value == r.value.forces_span, item);
    const auto passes = graspspan::filter(g);
    CHECK(passes.ok() && passes.value == r.value.passes && batch.data()[i] == r.value.passes, item);
    const auto c = graspspan::force_closure(g);
    CHECK(c.ok() && label_agrees(l[i].closure, c.value.force_closure), item);
    CHECK(c.value.force_closure || wrench_certificate_ok(&g, &c.value), item);
  }
}

void test_bad(const std::vector<graspspan::Grasp>& bad) {
  CHECK(bad.size() == 92, bad.size());
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const auto want = expected_status(&bad[i]);
    const long item = static_cast<long>(i) + 1;
    CHECK(want != GRASPSPAN_STATUS_OK, item);
    CHECK(graspspan::filter(bad[i]).status == want, item);
    CHECK(graspspan::filter_report(bad[i]).status == want, item);
    CHECK(graspspan::forces_span(bad[i].contacts).status == want, item);
    CHECK(graspspan::torques_span(bad[i].contacts, kOrigin).status == want, item);
    CHECK(graspspan::force_closure(bad[i]).status == want, item);
    CHECK(graspspan::force_closure_gjk(bad[i]).status == want, item);
  }
}

// Batches: BatchStatus, bool outputs in any container, strided layouts,
// threads; every answer equal to the single-grasp call.
void test_batches(const std::vector<graspspan::Grasp>& grasps, const std::vector<graspspan::Grasp>& bad) {
  std::vector<graspspan::Grasp> g(grasps.begin(), grasps.begin() + (grasps.size() < 500 ? grasps.size() : 500));
  g[100] = bad[0];
  g[300] = bad[1];
  const std::size_t n = g.size();
  std::vector<bool> single(n);
  std::vector<graspspan::Closure> single_closure(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto f = graspspan::filter(g[i]);
    const auto c = graspspan::force_closure(g[i]);
    CHECK(f.status == c.status, i);
    single[i] = f.value;
    single_closure[i] = c.ok() ? c.value : refused_slot();
  }
  CHECK(!graspspan::filter(g[100]).ok() && !graspspan::filter(g[300]).ok(), 0);
  const graspspan::Span<const graspspan::Grasp> all(g.data(), n);

  std::vector<bool> packed(n, true);
  const auto a = graspspan::filter_batch_into(all, packed);
  CHECK(a.status == expected_status(&bad[0]) && a.first_error_index == 100 && packed == single, 0);
  std::vector<std::uint8_t> bytes(n, 7);
  const auto b = graspspan::filter_batch_into(all, bytes);
  std::deque<bool> deque(n, true);
  const auto d = graspspan::filter_batch_into(all, deque);
  CHECK(b.first_error_index == 100 && d.first_error_index == 100, 0);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < n; ++i) {
    wrong += (bytes[i] != (single[i] ? 1 : 0)) + (deque[i] != single[i]);
  }
  CHECK(wrong == 0, wrong);
  std::bitset<3> bits;
  const auto t = graspspan::filter_batch_into(graspspan::Span<const graspspan::Grasp>(g.data(), 3), bits);
  CHECK(t.ok() && t.first_error_index == 3 && bits[0] == single[0] && bits[2] == single[2], 0);
  std::vector<bool> short_out(n - 1, true);
  CHECK(graspspan::filter_batch_into(all, short_out).status == GRASPSPAN_STATUS_INVALID_ARGUMENT &&
            short_out[0],
        0);

  std::unique_ptr<bool[]> plain(new bool[n]());
  const auto p = graspspan::filter_batch_indexed(all, graspspan::Span<bool>(plain.get(), n));
  CHECK(!p.ok() && p.first_error_index == 100, 0);
  std::vector<graspspan::Closure> closures(n);
  const auto c = graspspan::force_closure_batch(all, closures);
  CHECK(!c && c.first_error_index == 100, 0);
  wrong = 0;
  for (std::size_t i = 0; i < n; ++i) {
    wrong += plain[i] != single[i];
    wrong += !same_closure(closures[i], single_closure[i]);
  }
  CHECK(wrong == 0, wrong);
  CHECK(graspspan::force_closure_batch(all, graspspan::Span<graspspan::Closure>(closures.data(), 1)).status ==
            GRASPSPAN_STATUS_INVALID_ARGUMENT,
        0);

  // An N x 4 x 3 buffer of positions, normals in the grasp array itself
  // (stride 28 per contact), one shared mu of 0.5.
  std::vector<float> positions(12 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      const auto& q = g[i].contacts[k].position;
      float* out = &positions[12 * i + 3 * static_cast<std::size_t>(k)];
      out[0] = q.x;
      out[1] = q.y;
      out[2] = q.z;
    }
  }
  std::vector<graspspan::Grasp> half_mu = g;
  for (auto& grasp : half_mu) {
    for (auto& contact : grasp.contacts) {
      contact.mu = 0.5f;
    }
  }
  const float mu = 0.5f;
  const graspspan::StridedGrasps layout{
      graspspan::strided_vec3(positions.data(), 12 * sizeof(float), 3 * sizeof(float)),
      graspspan::strided_vec3(&g[0].contacts[0].normal.x, sizeof(graspspan::Grasp), sizeof(graspspan::Contact)),
      graspspan::strided_float(&mu, 0, 0)};
  std::unique_ptr<bool[]> strided(new bool[n]());
  std::vector<graspspan::Closure> strided_closures(n);
  const auto sf = graspspan::filter_batch_strided(layout, graspspan::Span<bool>(strided.get(), n));
  const auto sc = graspspan::force_closure_batch_strided(layout, strided_closures);
  // The expectation: the single-grasp calls on the same grasps with mu 0.5
  // (a bad mu of bad.txt becomes valid here).
  std::size_t first_bad = n;
  wrong = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto f = graspspan::filter(half_mu[i]);
    const auto cl = graspspan::force_closure(half_mu[i]);
    if (!f.ok() && first_bad == n) {
      first_bad = i;
      CHECK(sf.status == f.status && sc.status == f.status, i);
    }
    wrong += strided[i] != (f.ok() && f.value);
    graspspan::Closure want = cl.ok() ? cl.value : refused_slot();
    wrong += !same_closure(strided_closures[i], want);
  }
  CHECK(sf.first_error_index == first_bad && sc.first_error_index == first_bad, first_bad);
  CHECK(first_bad == n || !sf.ok(), first_bad);
  CHECK(wrong == 0, wrong);

#if defined(GRASPSPAN_PARALLEL)
  for (std::size_t threads : {0u, 1u, 2u, 5u}) {
    std::unique_ptr<bool[]> par(new bool[n]());
    std::vector<graspspan::Closure> par_closures(n);
    const auto pf = graspspan::filter_batch_parallel(all, graspspan::Span<bool>(par.get(), n), threads);
    const auto pc = graspspan::force_closure_batch_parallel(all, par_closures, threads);
    CHECK(pf.status == p.status && pf.first_error_index == 100 && pc.first_error_index == 100, threads);
    wrong = 0;
    for (std::size_t i = 0; i < n; ++i) {
      wrong += par[i] != single[i];
      wrong += !same_closure(par_closures[i], single_closure[i]);
    }
    CHECK(wrong == 0, threads);
  }
#endif
}

// The verifiers through the wrapper, on the library's own certificates.
void test_verifiers(const std::vector<graspspan::Grasp>& grasps) {
  std::size_t refuted = 0;
  for (std::size_t i = 0; i < grasps.size() && i < 500; ++i) {
    const auto& g = grasps[i];
    const auto r = graspspan::filter_report(g);
    const auto c = graspspan::force_closure(g);
    if (!r.value.forces_span) {
      const auto v = graspspan::verify_force_certificate(g.contacts, r.value.force_certificate);
      CHECK(v.ok() && v.value, i);
    }
    for (int k = 0; k < 4; ++k) {
      if (!r.value.torques_span[k]) {
        const auto v = graspspan::verify_torque_certificate(g.contacts, g.contacts[k].position,
                                                            r.value.torque_certificates[k]);
        CHECK(v.ok() && v.value, i);
      }
    }
    const auto w = graspspan::verify_wrench_certificate(g, c.value);
    CHECK(w.ok() && w.value == !c.value.force_closure, i);
    refuted += !c.value.force_closure;
  }
  CHECK(refuted > 10, refuted);
  const graspspan::Vec3 up{0.0f, 0.0f, 1.0f};
  CHECK(graspspan::verify_force_certificate(graspspan::Span<const graspspan::Contact>(), up).status ==
            GRASPSPAN_STATUS_INVALID_ARGUMENT,
        0);
}

// The three-way verdict through the wrapper on the reference set:
// graspspan::verdict() agrees with force_closure and with the labels (1:
// ForceClosure, 0: NotForceClosure); a ForceClosure answer's witness is
// accepted by verify_closure_witness (the Closure overload and the array
// overload alike, and the C function called directly), refused with any one
// force negated, and refused with status INVALID_ARGUMENT (value untouched)
// with a contact index of 4; other answers carry no witness, and their zero
// witness proves nothing.
void test_witnesses(const std::vector<graspspan::Grasp>& grasps, const std::vector<labels>& l) {
  std::size_t witnessed = 0;
  std::size_t refuted = 0;
  for (std::size_t i = 0; i < grasps.size() && i < l.size(); ++i) {
    const auto& g = grasps[i];
    const auto c = graspspan::force_closure(g);
    const graspspan::Verdict v = graspspan::verdict(c.value);
    CHECK(c.ok() && c.value.force_closure == (v == graspspan::Verdict::ForceClosure), i);
    CHECK(l[i].closure != 1 || v == graspspan::Verdict::ForceClosure, i);
    CHECK(l[i].closure != 0 || v == graspspan::Verdict::NotForceClosure, i);
    const auto w = graspspan::verify_closure_witness(g, c.value);
    const auto proof = graspspan::verify_proof(g, c.value);
    CHECK(proof.ok() && proof.value == (v != graspspan::Verdict::Undecided), i);
    if (v == graspspan::Verdict::ForceClosure) {
      ++witnessed;
      CHECK(w.ok() && w.value && no_certificate(c.value), i);
      const auto a = graspspan::verify_closure_witness(g, c.value.witness_contacts, c.value.witness_forces);
      bool direct = false;
      CHECK(graspspan_verify_closure_witness(&g, c.value.witness_contacts, c.value.witness_forces, &direct) ==
                    GRASPSPAN_STATUS_OK &&
                direct && a.ok() && a.value,
            i);
      for (int j = 0; j < 7; ++j) {
        graspspan::Vec3 forces[7];
        std::memcpy(forces, c.value.witness_forces, sizeof forces);
        forces[j] = graspspan::Vec3{-forces[j].x, -forces[j].y, -forces[j].z};
        const auto n = graspspan::verify_closure_witness(g, c.value.witness_contacts, forces);
        CHECK(n.ok() && !n.value, i * 10 + static_cast<std::size_t>(j));
      }
      std::uint32_t contacts[7];
      std::memcpy(contacts, c.value.witness_contacts, sizeof contacts);
      contacts[static_cast<int>(i % 7)] = 4;
      const auto bad = graspspan::verify_closure_witness(g, contacts, c.value.witness_forces);
      CHECK(bad.status == GRASPSPAN_STATUS_INVALID_ARGUMENT && !bad.value, i);
    } else {
      refuted += v == graspspan::Verdict::NotForceClosure;
      CHECK(no_witness(c.value) && w.ok() && !w.value, i);
      CHECK(v == graspspan::Verdict::NotForceClosure || no_certificate(c.value), i);
    }
  }
  CHECK(witnessed >= 700 && refuted >= 2000, witnessed);
  const graspspan::Grasp* none = nullptr;
  bool holds = true;
  CHECK(graspspan_verify_closure_witness(none, nullptr, nullptr, &holds) == GRASPSPAN_STATUS_NULL_POINTER && holds,
        0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  test_basics();
  test_reference(grasps_of(dir + "/grasps.txt"), labels_of(dir + "/labels.txt"));
  test_bad(grasps_of(dir + "/bad.txt"));
  test_batches(grasps_of(dir + "/grasps.txt"), grasps_of(dir + "/bad.txt"));
  test_verifiers(grasps_of(dir + "/grasps.txt"));
  test_witnesses(grasps_of(dir + "/grasps.txt"), labels_of(dir + "/labels.txt"));
  std::printf("%lu passed, %lu failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
