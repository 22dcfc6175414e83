// Every entry point of graspspan.h called from several threads at once on
// shared inputs, built with -fsanitize=thread: the library has no global or
// thread-local state, so the answers must equal the single-threaded ones
// and ThreadSanitizer must find no race. Outputs are per thread; inputs
// (the reference set, a strided copy, bad grasps) are shared read-only.
// The *_parallel batches start their own threads inside each caller's.
// Usage: test_threads DATA_DIR. Ends with "N passed, M failed".
#include <graspspan.hpp>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "data.h"

namespace {

std::atomic<unsigned long> passed{0};
std::atomic<unsigned long> failed{0};

void check(bool ok, const char* what, long item) {
  if (ok) {
    ++passed;
    return;
  }
  if (++failed <= 30) {
    std::fprintf(stderr, "FAIL: %s (item %ld)\n", what, item);
  }
}

#define CHECK(cond, item) check((cond), #cond, static_cast<long>(item))

// Field by field: the padding after force_closure is unspecified.
inline bool same_closure(const graspspan::Closure& a, const graspspan::Closure& b) {
  auto eq = [](const graspspan::Vec3& u, const graspspan::Vec3& v) { return u.x == v.x && u.y == v.y && u.z == v.z; };
  return a.force_closure == b.force_closure && eq(a.certificate_force, b.certificate_force) &&
         eq(a.certificate_torque, b.certificate_torque) && eq(a.certificate_origin, b.certificate_origin);
}


struct Shared {
  std::vector<graspspan::Grasp> grasps;  // reference set with bad grasps mixed in
  std::vector<float> mu;                 // N x 4, for the strided layout
  graspspan::StridedGrasps layout;
  // Single-threaded answers, computed before any thread starts.
  std::unique_ptr<bool[]> passes;
  std::vector<graspspan::Report> reports;
  std::vector<graspspan::Closure> closures;
  std::vector<graspspan::Closure> baseline;
  std::vector<graspspan::Status> status;
  std::size_t first_bad;
};

// Field by field: the padding after the bools is unspecified.
bool same_report(const graspspan::Report& a, const graspspan::Report& b) {
  auto eq = [](const graspspan::Vec3& u, const graspspan::Vec3& v) { return u.x == v.x && u.y == v.y && u.z == v.z; };
  bool same = a.forces_span == b.forces_span && a.passes == b.passes && eq(a.force_certificate, b.force_certificate);
  for (int k = 0; k < 4; ++k) {
    same = same && a.torques_span[k] == b.torques_span[k] && eq(a.torque_certificates[k], b.torque_certificates[k]);
  }
  return same;
}

// One thread's work: every entry point on every grasp, from `offset` on (so
// threads run different functions on the same memory at the same time).
void work(const Shared& s, std::size_t offset) {
  const std::size_t n = s.grasps.size();
  const graspspan::Span<const graspspan::Grasp> all(s.grasps.data(), n);
  std::size_t wrong = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = (j + offset) % n;
    const auto& g = s.grasps[i];
    const auto f = graspspan::filter(g);
    const auto r = graspspan::filter_report(g);
    const auto c = graspspan::force_closure(g);
    const auto b = graspspan::force_closure_gjk(g, 16);
    const auto fs = graspspan::forces_span(g.contacts);
    const auto ts = graspspan::torques_span(g.contacts, g.contacts[i % 4].position);
    wrong += f.status != s.status[i] || r.status != s.status[i] || c.status != s.status[i] ||
             b.status != s.status[i] || fs.status != s.status[i] || ts.status != s.status[i];
    if (s.status[i] != GRASPSPAN_STATUS_OK) {
      continue;
    }
    wrong += f.value != s.passes[i] || !same_report(r.value, s.reports[i]) ||
             !same_closure(c.value, s.closures[i]) ||
             !same_closure(b.value, s.baseline[i]) || fs.value != s.reports[i].forces_span;
    if (!r.value.forces_span) {
      const auto v = graspspan::verify_force_certificate(g.contacts, r.value.force_certificate);
      wrong += !(v.ok() && v.value);
    }
    if (!r.value.torques_span[i % 4]) {
      const auto v = graspspan::verify_torque_certificate(g.contacts, g.contacts[i % 4].position,
                                                          r.value.torque_certificates[i % 4]);
      wrong += !(v.ok() && v.value);
    }
    const auto w = graspspan::verify_wrench_certificate(g, c.value);
    wrong += !(w.ok() && w.value == !c.value.force_closure);
    wrong += graspspan::status_str(s.status[i]) == nullptr || graspspan::version() == nullptr;
  }
  check(wrong == 0, "single-grasp entry points agree with the single-threaded answers", static_cast<long>(wrong));

  // The batches, each writing this thread's own outputs.
  std::unique_ptr<bool[]> passes(new bool[n + 1]());
  std::vector<graspspan::Closure> closures(n);
  auto check_batch = [&](const char* what, graspspan::BatchStatus st, bool with_passes, bool with_closures) {
    std::size_t bad = st.first_error_index != s.first_bad || st.status != s.status[s.first_bad];
    for (std::size_t i = 0; i < n; ++i) {
      bad += with_passes && passes[i] != s.passes[i];
      bad += with_closures && !same_closure(closures[i], s.closures[i]);
    }
    check(bad == 0, what, static_cast<long>(bad));
  };
  check_batch("filter_batch_indexed", graspspan::filter_batch_indexed(all, graspspan::Span<bool>(passes.get(), n)),
              true, false);
  check(graspspan::filter_batch(all, graspspan::Span<bool>(passes.get(), n)) == s.status[s.first_bad],
        "filter_batch", 0);
  check_batch("force_closure_batch", graspspan::force_closure_batch(all, closures), false, true);
  check_batch("filter_batch_strided",
              graspspan::filter_batch_strided(s.layout, graspspan::Span<bool>(passes.get(), n)), true, false);
  check_batch("force_closure_batch_strided", graspspan::force_closure_batch_strided(s.layout, closures), false,
              true);
  check_batch("filter_batch_parallel",
              graspspan::filter_batch_parallel(all, graspspan::Span<bool>(passes.get(), n), 3), true, false);
  check_batch("force_closure_batch_parallel", graspspan::force_closure_batch_parallel(all, closures, 2), false,
              true);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  graspspan_grasp* raw = nullptr;
  const std::size_t total = read_grasps((dir + "/grasps.txt").c_str(), &raw);
  graspspan_grasp* bad = nullptr;
  const std::size_t nbad = read_grasps((dir + "/bad.txt").c_str(), &bad);
  CHECK(total == 2800 && nbad == 92, total);
  if (total < 1000 || nbad < 3) {
    std::printf("%lu passed, %lu failed\n", passed.load(), failed.load() + 1);
    return 1;
  }
  // ThreadSanitizer slows everything down: 1,000 grasps are plenty.
  Shared s;
  s.grasps.assign(raw, raw + 1000);
  s.grasps[250] = bad[0];
  s.grasps[600] = bad[50];
  s.grasps[999] = bad[91];
  std::free(raw);
  std::free(bad);
  const std::size_t n = s.grasps.size();
  s.mu.resize(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      s.mu[4 * i + static_cast<std::size_t>(k)] = s.grasps[i].contacts[k].mu;
    }
  }
  s.layout = graspspan::StridedGrasps{
      graspspan::strided_vec3(&s.grasps[0].contacts[0].position.x, sizeof(graspspan::Grasp),
                              sizeof(graspspan::Contact)),
      graspspan::strided_vec3(&s.grasps[0].contacts[0].normal.x, sizeof(graspspan::Grasp),
                              sizeof(graspspan::Contact)),
      graspspan::strided_float(s.mu.data(), 4 * sizeof(float), sizeof(float))};
  s.passes.reset(new bool[n]());
  s.reports.resize(n);
  s.closures.resize(n);
  s.baseline.resize(n);
  s.status.resize(n);
  s.first_bad = n;
  for (std::size_t i = 0; i < n; ++i) {
    const auto f = graspspan::filter(s.grasps[i]);
    s.status[i] = f.status;
    s.passes[i] = f.value;
    s.reports[i] = graspspan::filter_report(s.grasps[i]).value;
    s.closures[i] = graspspan::force_closure(s.grasps[i]).value;
    s.baseline[i] = graspspan::force_closure_gjk(s.grasps[i], 16).value;
    if (f.status != GRASPSPAN_STATUS_OK && s.first_bad == n) {
      s.first_bad = i;
    }
  }
  CHECK(s.first_bad == 250, s.first_bad);

  constexpr std::size_t threads = 4;
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threads; ++t) {
    pool.emplace_back(work, std::cref(s), t * n / threads);
  }
  for (auto& t : pool) {
    t.join();
  }
  std::printf("%zu threads at once on %zu grasps\n", threads, n);
  std::printf("%lu passed, %lu failed\n", passed.load(), failed.load());
  return failed == 0 ? 0 : 1;
}
