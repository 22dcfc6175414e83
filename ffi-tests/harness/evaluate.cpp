// See evaluate.hpp.
//
// Why GJK(32) and qhull(32) may disagree, and the band that explains it:
// both decide whether the origin is interior to the hull of the same 128
// primitive wrenches, but with different thresholds. qhull (double) calls
// the grasp force closure when the origin is more than 1e-9 inside every
// facet. The library's GJK (f32) answers "force closure" only when the
// origin is strictly inside a 7-point simplex of hull points by more than
// 1e-5 of the largest support-point norm and the simplex is well shaped;
// anywhere nearer the boundary it answers "not force closure" (the
// baseline's conservative side). Its torque scale (levers scaled by a power
// of two to [1, 2) per component) differs from the peer's (largest radius
// 1) by a factor of 1 to 2√3, which changes distances by at most that
// factor. So disagreements are expected when the qhull margin is below a
// few times 1e-5; kAgreementBand = 1e-4 leaves room for the f32 rounding of
// the pyramid edges (about 1e-7) and the shape condition. A disagreement
// farther out than the band is a failure (a hard check: with the baseline's
// f64 interior search there is no "known defect" path). Where the qhull32 verdict is
// implied by qhull8 (nested pyramids, see evaluate()) its margin is unknown:
// the verdict is compared, and qhull8's margin is a lower bound of qhull32's
// (hull8 is inside hull32), so a GJK32 "not force closure" against it is
// outside the band when that bound is above 1e-4; when the bound is inside
// the band, the full 32-sided hull is run for the margin itself.
#include "evaluate.hpp"

#include <algorithm>
#include <atomic>
#include <cinttypes>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <thread>

#include "certcheck.hpp"
#include "graspspan.hpp"
#include "qhull_peer.hpp"
#include "sampling.hpp"

namespace harness {

std::string format(const char* fmt, ...) {
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

namespace {

bool parse_unsigned(const char* text, std::uint64_t& out) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (*end != '\0') return false;
  out = v;
  return true;
}

}  // namespace

bool parse_options(int argc, char** argv, const std::string& default_models, Options& out) {
  out.models = default_models;
  std::uint64_t v = 0;
  if (const char* env = std::getenv("GRASPSPAN_HARNESS_GRASPS")) {
    if (!parse_unsigned(env, v) || v == 0) {
      std::fprintf(stderr, "GRASPSPAN_HARNESS_GRASPS must be a positive integer\n");
      return false;
    }
    out.grasps = static_cast<std::size_t>(v);
  }
  std::size_t threads = out.threads;
  const char* sample_vars[4] = {"GRASPSPAN_HARNESS_QHULL32", "GRASPSPAN_HARNESS_QHULL8", "GRASPSPAN_HARNESS_QHULL_CROSS",
                                "GRASPSPAN_HARNESS_THREADS"};
  std::size_t* samples[4] = {&out.qhull32, &out.qhull8, &out.qhull32_cross, &threads};
  for (int k = 0; k < 4; ++k) {
    if (const char* env = std::getenv(sample_vars[k])) {
      if (!parse_unsigned(env, v)) {
        std::fprintf(stderr, "%s must be an unsigned integer\n", sample_vars[k]);
        return false;
      }
      *samples[k] = static_cast<std::size_t>(v);
    }
  }
  if (threads == 0 || threads > 64) {
    std::fprintf(stderr, "GRASPSPAN_HARNESS_THREADS must be 1 to 64\n");
    return false;
  }
  out.threads = static_cast<unsigned>(threads);
  if (const char* env = std::getenv("GRASPSPAN_HARNESS_SEED")) {
    if (!parse_unsigned(env, out.seed)) {
      std::fprintf(stderr, "GRASPSPAN_HARNESS_SEED must be an unsigned integer\n");
      return false;
    }
  }
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    if (arg == "--grasps" && parse_unsigned(value, v) && v > 0) {
      out.grasps = static_cast<std::size_t>(v);
    } else if (arg == "--seed" && parse_unsigned(value, v)) {
      out.seed = v;
    } else if (arg == "--qhull32" && parse_unsigned(value, v)) {
      out.qhull32 = static_cast<std::size_t>(v);
    } else if (arg == "--qhull8" && parse_unsigned(value, v)) {
      out.qhull8 = static_cast<std::size_t>(v);
    } else if (arg == "--models" && value != nullptr) {
      out.models = value;
    } else {
      std::fprintf(stderr, "usage: %s [--grasps N] [--qhull32 K] [--qhull8 K] [--seed S] [--models DIR]\n", argv[0]);
      return false;
    }
    ++i;
  }
  return true;
}

void Checks::expect(bool ok, const std::string& name, const std::string& detail) {
  (ok ? passed_ : failed_) += 1;
  std::printf("%s: %s%s%s\n", ok ? "PASS" : "FAIL", name.c_str(), detail.empty() ? "" : " — ", detail.c_str());
}

int Checks::finish() const {
  std::printf("%d passed, %d failed\n", passed_, failed_);
  std::fflush(stdout);
  return failed_ == 0 ? 0 : 1;
}

namespace {

/// CPU time of this thread: the machine is shared, wall time is not ours.
double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// CPU time of the whole process (all threads) and wall time, in seconds.
double process_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double wall_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Runs body(i) for every grasp and returns the CPU ns per grasp.
template <typename Body>
double ns_per_grasp(std::size_t n, Body body) {
  const double start = thread_seconds();
  for (std::size_t i = 0; i < n; ++i) body(i);
  return 1e9 * (thread_seconds() - start) / static_cast<double>(n);
}

/// Everything the library and the peer said about one grasp.
struct Verdicts {
  bool filter = false;
  graspspan::Report report{};
  graspspan::Closure exact{};
  graspspan::Closure gjk32{};
  graspspan::Closure gjk8{};
  QhullAnswer qhull32;
  QhullAnswer qhull8;
};

/// Where a qhull32 verdict came from (see evaluate()).
enum class Source { run, implied, proved };

const char* source_name(Source s) {
  return s == Source::run ? "run" : (s == Source::implied ? "implied by qhull8" : "certificate proof");
}

/// What a verdict's `margin` is: the margin qhull computed, a lower bound
/// (force closure from the good-facet pass, which builds a sub-hull, or
/// implied by qhull8: margin32 >= margin8), or an upper bound (a
/// certificate proof: the origin is at most that far inside).
enum class Bound { exact, lower, upper };

Bound bound_of(Source s, const QhullAnswer& q) {
  if (s == Source::proved) return Bound::upper;
  if (s == Source::implied || (q.by_good_facets && q.force_closure)) return Bound::lower;
  return Bound::exact;
}

/// Disagreements printed in full (exact f32 bits) per pyramid size.
constexpr std::size_t kDumped = 20;

/// Agreement of the GJK baseline and the qhull peer on one pyramid size.
struct Agreement {
  std::size_t both_fc = 0, both_not = 0, gjk_only = 0, qhull_only = 0, outside_band = 0;
  double largest_margin = 0.0;  // largest |qhull margin| among disagreements
  std::size_t by_decade[5] = {};  // |margin| <= 1e-9, 1e-7, 1e-5, 1e-4, beyond

  /// Counts one grasp; true when it is a disagreement outside the band.
  /// The margin is known exactly only for a qhull run; a lower bound above
  /// the band is outside it, a lower bound inside the band is not left
  /// here (evaluate() re-runs the full hull for it, else it counts as
  /// outside), and a proof's upper bound says nothing about how far outside
  /// the origin is: all such cases count as outside (a failure).
  bool add(bool gjk, const QhullAnswer& q, Bound bound) {
    if (gjk == q.force_closure) {
      (gjk ? both_fc : both_not) += 1;
      return false;
    }
    (gjk ? gjk_only : qhull_only) += 1;
    const double m = std::fabs(q.margin);
    largest_margin = std::max(largest_margin, m);
    const double edges[4] = {1e-9, 1e-7, 1e-5, 1e-4};
    std::size_t d = 0;
    while (d < 4 && m > edges[d]) ++d;
    by_decade[d] += 1;
    // A failed hull (exit != 0) has no margin: it is explained only when
    // the input was flat in double (then GJK cannot be clear of a facet).
    const bool outside = m > kAgreementBand || bound != Bound::exact || (q.exitcode != 0 && gjk);
    outside_band += outside;
    return outside;
  }
  std::size_t disagreements() const { return gjk_only + qhull_only; }
};

/// Prints a grasp exactly (hex floats: the f32 inputs' bits) so a failure
/// can be replayed, with both answers.
void dump(const char* why, const graspspan_grasp& g, const QhullAnswer& q, const char* source,
          const graspspan_closure& gjk) {
  std::printf("  %s (qhull %s: %s, margin %.3g, exit %d, %d facets; GJK: %s):", why, source,
              q.force_closure ? "FC" : "not FC", q.margin, q.exitcode, q.facets, gjk.force_closure ? "FC" : "not FC");
  for (const graspspan_contact& c : g.contacts) {
    std::printf(" {{%a,%a,%a},{%a,%a,%a},%a}", c.position.x, c.position.y, c.position.z, c.normal.x, c.normal.y,
                c.normal.z, c.mu);
  }
  std::printf("\n");
}

std::string describe(const char* name, const Agreement& a) {
  return format("%s: both FC %zu, both not %zu, GJK-only FC %zu, qhull-only FC %zu; |margin| of "
                "disagreements <=1e-9:%zu <=1e-7:%zu <=1e-5:%zu <=1e-4:%zu beyond:%zu (largest %.2g); "
                "outside the band %zu",
                name, a.both_fc, a.both_not, a.gjk_only, a.qhull_only, a.by_decade[0], a.by_decade[1],
                a.by_decade[2], a.by_decade[3], a.by_decade[4], a.largest_margin, a.outside_band);
}

/// Checks that the peer's 8-sided pyramids are nested in its 32-sided ones
/// bit for bit: edge angle e of 8 equals edge angle 4e of 32, and on every
/// grasp the 32 wrenches of 8 sides equal wrenches 4e of the 128. nested[i]
/// is true where they do (only there is qhull32 implied by qhull8).
void nested_pyramids(const std::vector<graspspan_grasp>& grasps, std::vector<bool>& nested,
                     std::size_t& angle_mismatch, std::size_t& grasp_mismatch) {
  for (int e = 0; e < 8; ++e) {
    const double a = QhullPeer::edge_angle(e, 8), b = QhullPeer::edge_angle(4 * e, 32);
    angle_mismatch += std::memcmp(&a, &b, sizeof a) != 0;
  }
  QhullPeer peer;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const std::vector<double> w8 = peer.wrenches(grasps[i], 8);
    const std::vector<double>& w32 = peer.wrenches(grasps[i], 32);
    bool same = angle_mismatch == 0 && w8.size() == 4 * 8 * 6 && w32.size() == 4 * 32 * 6;
    for (std::size_t k = 0; same && k < 4 * 8; ++k) {
      const std::size_t contact = k / 8, edge = k % 8;
      same = std::memcmp(&w8[6 * k], &w32[6 * (32 * contact + 4 * edge)], 6 * sizeof(double)) == 0;
    }
    nested[i] = same;
    grasp_mismatch += !same;
  }
}

/// Runs body(peer, i) for every i in `items` on `threads` threads, each
/// with its own qhull context (libqhull_r is reentrant), and adds each
/// call's thread CPU time to seconds[i].
template <typename Body>
void parallel_qhull(const std::vector<std::size_t>& items, unsigned threads, std::vector<double>& seconds,
                    Body body) {
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    QhullPeer peer;
    for (std::size_t k = next++; k < items.size(); k = next++) {
      const double start = thread_seconds();
      body(peer, items[k]);
      seconds[items[k]] += thread_seconds() - start;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

/// A uniform sample of k of the n indices (all when k >= n).
std::vector<bool> uniform_sample(std::size_t n, std::size_t k, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  Rng rng(seed);
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  std::vector<bool> taken(n, false);
  for (std::size_t i = 0; i < std::min(k, n); ++i) taken[order[i]] = true;
  return taken;
}

std::vector<std::size_t> indices_where(const std::vector<bool>& mask) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (mask[i]) out.push_back(i);
  }
  return out;
}

double mean_ns(const std::vector<double>& seconds, const std::vector<std::size_t>& items) {
  double sum = 0;
  for (std::size_t i : items) sum += seconds[i];
  return items.empty() ? NAN : 1e9 * sum / static_cast<double>(items.size());
}

/// GRASPSPAN_HARNESS_QHULL_BENCH="opts|opts|...": times each qhull option
/// string on the first GRASPSPAN_HARNESS_QHULL_BENCH_N grasps (default 12)
/// at GRASPSPAN_HARNESS_QHULL_BENCH_SIDES (default 32) and compares the
/// answers with the first string's. "%d" in a string is replaced by the
/// index of an appended origin point (for 'QGn').
void bench_qhull_options(const std::vector<graspspan_grasp>& grasps) {
  const char* list = std::getenv("GRASPSPAN_HARNESS_QHULL_BENCH");
  if (list == nullptr) return;
  const char* nvar = std::getenv("GRASPSPAN_HARNESS_QHULL_BENCH_N");
  const char* svar = std::getenv("GRASPSPAN_HARNESS_QHULL_BENCH_SIDES");
  const std::size_t k = std::min(grasps.size(), static_cast<std::size_t>(nvar ? std::atoi(nvar) : 12));
  const int sides = svar ? std::atoi(svar) : 32;
  std::vector<std::string> variants;
  for (std::string rest = list;;) {
    const std::size_t bar = rest.find('|');
    variants.push_back(rest.substr(0, bar));
    if (bar == std::string::npos) break;
    rest = rest.substr(bar + 1);
  }
  QhullPeer peer;
  std::vector<QhullAnswer> first(k);
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const bool with_origin = variants[v].find("%d") != std::string::npos;
    const std::string options = with_origin ? format(variants[v].c_str(), 4 * sides) : variants[v];
    std::size_t fc = 0, differ = 0, errors = 0, facets = 0, good = 0, fallbacks = 0;
    double worst = 0.0, joggle = 0.0, seconds = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      const double start = thread_seconds();
      const QhullAnswer a = options == "decide" ? peer.test(grasps[i], sides)
                                                : peer.run(grasps[i], sides, options.c_str(), with_origin);
      fallbacks += options == "decide" && !a.by_good_facets;
      seconds += thread_seconds() - start;
      if (v == 0) first[i] = a;
      fc += a.force_closure;
      differ += a.force_closure != first[i].force_closure;
      errors += a.exitcode != 0;
      facets += static_cast<std::size_t>(a.facets);
      good += static_cast<std::size_t>(a.good);
      joggle = std::max(joggle, a.joggle);
      if (a.force_closure == first[i].force_closure && a.exitcode == 0) {
        worst = std::max(worst, std::fabs(a.margin - first[i].margin));
      }
    }
    std::printf("qhull bench %d sides, \"%s\": %.3g ms per call (thread CPU, %zu grasps), FC %zu, differ from "
                "first %zu, errors %zu, mean facets %.0f, good %zu, full-hull fallbacks %zu, max |margin diff| %.2g, max joggle %.2g\n",
                sides, options.c_str(), 1e3 * seconds / static_cast<double>(k), k, fc, differ, errors,
                static_cast<double>(facets) / static_cast<double>(k), good, fallbacks, worst, joggle);
    std::fflush(stdout);
  }
}
}  // namespace

void evaluate(const std::string& harness, const std::vector<graspspan_grasp>& grasps, const Options& options,
              Checks& checks) {
  const double cpu_before = process_seconds(), wall_start = wall_seconds();
  bench_qhull_options(grasps);
  const std::size_t n = grasps.size();
  std::vector<Verdicts> v(n);
  std::size_t bad_status = 0;

  // One timed pass per library entry point over all grasps; verdicts kept.
  const double ns_filter = ns_per_grasp(n, [&](std::size_t i) {
    const auto r = graspspan::filter(grasps[i]);
    bad_status += r.ok() ? 0 : 1;
    v[i].filter = r.value;
  });
  const double ns_exact = ns_per_grasp(n, [&](std::size_t i) {
    const auto r = graspspan::force_closure(grasps[i]);
    bad_status += r.ok() ? 0 : 1;
    v[i].exact = r.value;
  });
  const double ns_gjk32 = ns_per_grasp(n, [&](std::size_t i) {
    const auto r = graspspan::force_closure_gjk(grasps[i], 32);
    bad_status += r.ok() ? 0 : 1;
    v[i].gjk32 = r.value;
  });
  const double ns_gjk8 = ns_per_grasp(n, [&](std::size_t i) {
    const auto r = graspspan::force_closure_gjk(grasps[i], 8);
    bad_status += r.ok() ? 0 : 1;
    v[i].gjk8 = r.value;
  });
  const double ns_report = ns_per_grasp(n, [&](std::size_t i) {
    const auto r = graspspan::filter_report(grasps[i]);
    bad_status += r.ok() ? 0 : 1;
    v[i].report = r.value;
  });

  // The qhull peer on 8 sides decides every grasp (the good-facet pass
  // first where the exact test says force closure, see qhull_peer.cpp).
  const unsigned threads = options.threads;
  const std::vector<bool> run8 = uniform_sample(n, options.qhull8, options.seed + 8);
  const std::vector<std::size_t> items8 = indices_where(run8);
  std::vector<double> sec8(n, 0.0), sec32(n, 0.0), sec32_pass(n, 0.0), sec8_full(n, 0.0), sec_refine(n, 0.0);
  parallel_qhull(items8, threads, sec8,
                 [&](QhullPeer& peer, std::size_t i) { v[i].qhull8 = peer.test(grasps[i], 8, v[i].exact.force_closure); });

  // On 32 sides (about 0.5 s of CPU per full hull, too much for 2 x 10^4
  // grasps in CI) each grasp's verdict comes from one of three sources:
  //  - implied by qhull8: the 8 edges of each 8-sided pyramid are 8 of the
  //    32 edges of the 32-sided one, bit for bit (nested_pyramids below), so
  //    the 32 wrenches are a subset of the 128 and their hull is inside the
  //    128's. qhull8 force closure (the origin more than 1e-9 inside every
  //    facet, i.e. a ball of radius margin8 about the origin inside hull8)
  //    puts the same ball inside hull32: every facet of hull32 is at least
  //    margin8 > 1e-9 from the origin, so qhull32 answers force closure too,
  //    with margin32 >= margin8 (qhull's own rounding, about 1e-13 here, is
  //    far below the 1e-9 threshold). The uniform sample checks this.
  //  - proved by a certificate: a library certificate (filter report or
  //    complete test) whose hyperplane has all 128 primitive wrenches within
  //    kProofSlack of its non-negative side (long double,
  //    certcheck::best_pyramid_separation) proves that the origin is at most
  //    that far inside their hull, so the peer (which needs more than 1e-9)
  //    cannot answer force closure.
  //  - run: qhull32 itself, on a uniform sample (full hull alone, whatever
  //    the other two say: it times qhull32 and cross-checks both), and
  //    wherever neither of the other two applies.
  constexpr double kProofSlack = 1e-10;
  std::vector<bool> nested(n, false);
  std::size_t angle_mismatch = 0, wrench_mismatch = 0;
  nested_pyramids(grasps, nested, angle_mismatch, wrench_mismatch);
  std::vector<double> separation(n, HUGE_VAL);
  std::vector<bool> proved32(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].filter || !v[i].exact.force_closure) {
      separation[i] = static_cast<double>(certcheck::best_pyramid_separation(grasps[i], v[i].report, v[i].exact, 32));
    }
    proved32[i] = separation[i] <= kProofSlack;
  }
  const std::vector<bool> uniform32 = uniform_sample(n, options.qhull32, options.seed + 32);
  std::vector<Source> source32(n, Source::run);
  std::vector<std::size_t> sample32, rest32;
  for (std::size_t i = 0; i < n; ++i) {
    const bool implied = run8[i] && nested[i] && v[i].qhull8.force_closure;
    if (uniform32[i]) {
      sample32.push_back(i);
    } else if (implied) {
      source32[i] = Source::implied;
    } else if (proved32[i]) {
      source32[i] = Source::proved;
    } else {
      rest32.push_back(i);
    }
  }
  parallel_qhull(sample32, threads, sec32, [&](QhullPeer& peer, std::size_t i) { v[i].qhull32 = peer.full(grasps[i], 32); });
  parallel_qhull(rest32, threads, sec32,
                 [&](QhullPeer& peer, std::size_t i) { v[i].qhull32 = peer.test(grasps[i], 32, v[i].exact.force_closure); });
  for (std::size_t i = 0; i < n; ++i) {
    if (source32[i] == Source::implied) {
      v[i].qhull32 = QhullAnswer{};
      v[i].qhull32.force_closure = true;
      v[i].qhull32.margin = v[i].qhull8.margin;  // a lower bound of the 32-sided margin
    } else if (source32[i] == Source::proved) {
      v[i].qhull32 = QhullAnswer{};
      v[i].qhull32.margin = separation[i];  // an upper bound of the 32-sided margin
    }
  }
  // Where a force-closure verdict comes with a lower bound of the margin
  // only (implied by qhull8, or the good-facet pass) and GJK says "not
  // force closure", the band check needs the margin itself: the full hull
  // gives it (a lower bound above the band is already a failure).
  std::vector<std::size_t> refine32, refine8;
  for (std::size_t i = 0; i < n; ++i) {
    if (!v[i].gjk32.force_closure && bound_of(source32[i], v[i].qhull32) == Bound::lower &&
        v[i].qhull32.margin <= kAgreementBand) {
      refine32.push_back(i);
    }
    if (run8[i] && !v[i].gjk8.force_closure && bound_of(Source::run, v[i].qhull8) == Bound::lower &&
        v[i].qhull8.margin <= kAgreementBand) {
      refine8.push_back(i);
    }
  }
  parallel_qhull(refine32, threads, sec_refine, [&](QhullPeer& peer, std::size_t i) {
    v[i].qhull32 = peer.full(grasps[i], 32);
    source32[i] = Source::run;
  });
  parallel_qhull(refine8, threads, sec_refine, [&](QhullPeer& peer, std::size_t i) { v[i].qhull8 = peer.full(grasps[i], 8); });

  // The good-facet pass against the full hull alone: on 32 sides on the
  // first sample grasps where the exact test says force closure (the pass
  // is only tried there), on 8 sides on a uniform sample (which also times
  // the full 8-sided hull). The answers must be the same.
  std::vector<std::size_t> cross32, cross8;
  for (std::size_t i : sample32) {
    if (v[i].exact.force_closure && cross32.size() < options.qhull32_cross) cross32.push_back(i);
  }
  const std::vector<bool> uniform8 = uniform_sample(n, 25 * options.qhull32_cross, options.seed + 88);
  for (std::size_t i : items8) {
    if (uniform8[i]) cross8.push_back(i);
  }
  std::vector<QhullAnswer> pass32(n), full8(n);
  parallel_qhull(cross32, threads, sec32_pass, [&](QhullPeer& peer, std::size_t i) { pass32[i] = peer.test(grasps[i], 32); });
  parallel_qhull(cross8, threads, sec8_full, [&](QhullPeer& peer, std::size_t i) { full8[i] = peer.full(grasps[i], 8); });
  std::size_t cross_differ = 0, fast32 = 0, fast8 = 0;
  for (std::size_t i : cross32) cross_differ += pass32[i].force_closure != v[i].qhull32.force_closure;
  for (std::size_t i : cross8) cross_differ += full8[i].force_closure != v[i].qhull8.force_closure;
  for (std::size_t i : rest32) fast32 += v[i].qhull32.by_good_facets;
  for (std::size_t i : items8) fast8 += v[i].qhull8.by_good_facets;
  const double ns_qhull32_full = mean_ns(sec32, sample32), ns_qhull32_pass = mean_ns(sec32_pass, cross32);
  const double ns_qhull32_rest = mean_ns(sec32, rest32);
  const double ns_qhull8 = mean_ns(sec8, items8), ns_qhull8_full = mean_ns(sec8_full, cross8);

  // Consistency of the three sources where more than one is known.
  std::size_t by_run = 0, by_implied = 0, by_proof = 0, refined = 0;
  std::size_t sample_q8_fc = 0, nesting_violated = 0, proof_checked = 0, proof_contradicted = 0;
  for (std::size_t i = 0; i < n; ++i) {
    by_run += source32[i] == Source::run;
    by_implied += source32[i] == Source::implied;
    by_proof += source32[i] == Source::proved;
    const bool q8_fc = run8[i] && v[i].qhull8.force_closure;
    if (source32[i] == Source::run) {
      sample_q8_fc += uniform32[i] && q8_fc;
      nesting_violated += q8_fc && !v[i].qhull32.force_closure;
    }
    if (proved32[i] && (source32[i] == Source::run || q8_fc)) {
      ++proof_checked;
      proof_contradicted += v[i].qhull32.force_closure || q8_fc;
    }
  }
  for (std::size_t i : refine32) refined += source32[i] == Source::run;

  std::size_t filter_vs_report = 0, report_bad = 0, closure_bad = 0, closure_checked = 0;
  int report_checked = 0;
  std::size_t q32_rejected_by_filter = 0, q32_rejected_by_exact = 0, gjk_not_exact = 0;
  std::size_t exact_not_filter = 0, linearization_loss = 0, linearization_known = 0;
  std::size_t count_filter = 0, count_exact = 0, count_gjk32 = 0, count_gjk8 = 0, count_q32 = 0, count_q8 = 0;
  std::size_t q32_flat = 0, q32_other_error = 0, q8_flat = 0, q8_other_error = 0;
  Agreement agree32, agree8;
  for (std::size_t i = 0; i < n; ++i) {
    const Verdicts& r = v[i];
    const graspspan_grasp& g = grasps[i];
    count_filter += r.filter;
    count_exact += r.exact.force_closure;
    count_gjk32 += r.gjk32.force_closure;
    count_gjk8 += r.gjk8.force_closure;
    filter_vs_report += r.filter != r.report.passes;
    report_bad += static_cast<std::size_t>(certcheck::report_failures(g, r.report, report_checked));
    closure_checked += r.exact.force_closure ? 0 : 1;
    closure_bad += static_cast<std::size_t>(certcheck::closure_failures(g, r.exact));
    gjk_not_exact += (r.gjk32.force_closure || r.gjk8.force_closure) && !r.exact.force_closure;
    exact_not_filter += r.exact.force_closure && !r.filter;
    count_q32 += r.qhull32.force_closure;
    q32_flat += r.qhull32.exitcode == QhullAnswer::kFlat;
    q32_other_error += r.qhull32.exitcode != 0 && r.qhull32.exitcode != QhullAnswer::kFlat;
    q32_rejected_by_filter += r.qhull32.force_closure && !r.filter;
    q32_rejected_by_exact += r.qhull32.force_closure && !r.exact.force_closure;
    linearization_loss += r.exact.force_closure && !r.qhull32.force_closure;
    linearization_known += r.exact.force_closure;
    if (agree32.add(r.gjk32.force_closure, r.qhull32, bound_of(source32[i], r.qhull32)) &&
        agree32.outside_band <= kDumped) {
      dump("GJK32/qhull32 disagreement outside the band", g, r.qhull32, source_name(source32[i]), r.gjk32);
    }
    if (run8[i]) {
      count_q8 += r.qhull8.force_closure;
      q8_flat += r.qhull8.exitcode == QhullAnswer::kFlat;
      q8_other_error += r.qhull8.exitcode != 0 && r.qhull8.exitcode != QhullAnswer::kFlat;
      if (agree8.add(r.gjk8.force_closure, r.qhull8, bound_of(Source::run, r.qhull8)) &&
          agree8.outside_band <= kDumped) {
        dump("GJK8/qhull8 disagreement outside the band", g, r.qhull8, "run", r.gjk8);
      }
    }
  }

  std::printf("%s: %zu grasps; force closure by the filter (passes) %zu, exact %zu, GJK32 %zu, GJK8 %zu\n",
              harness.c_str(), n, count_filter, count_exact, count_gjk32, count_gjk8);
  std::printf("qhull peer, 8 sides: qhull on %zu of %zu grasps (%zu by the good-facet pass, %zu by the full hull, %zu "
              "re-run for the band); %u threads\n",
              items8.size(), n, fast8, items8.size() - fast8, refine8.size(), threads);
  std::printf("qhull peer, 32 sides, verdict of each of the %zu grasps: run %zu (uniform sample %zu, full hull; "
              "neither implied nor proved %zu, %zu of them by the good-facet pass; %zu re-run for the band), implied "
              "by qhull8 force closure %zu, certificate proof %zu (all 128 primitive wrenches within %.0e of a "
              "certificate's hyperplane; long double)\n",
              n, by_run, sample32.size(), rest32.size(), fast32, refined, by_implied, by_proof, kProofSlack);
  std::printf("nested pyramids: 8-sided edge angles and wrenches equal the 32-sided ones at every 4th edge, bit for "
              "bit: %zu angle and %zu grasp mismatches; on the uniform sample qhull8 force closure %zu of %zu, "
              "qhull32 not force closure on %zu of them (over every grasp qhull32 ran on: %zu)\n",
              angle_mismatch, wrench_mismatch, sample_q8_fc, sample32.size(),
              static_cast<std::size_t>(std::count_if(sample32.begin(), sample32.end(), [&](std::size_t i) {
                return v[i].qhull8.force_closure && !v[i].qhull32.force_closure;
              })),
              nesting_violated);
  std::printf("certificate proofs also decided by qhull32 or qhull8: %zu, of them force closure for the peer: %zu\n",
              proof_checked, proof_contradicted);
  std::printf("qhull force closure 32 / 8 sides: %zu / %zu; exits flat %zu / %zu, other errors %zu / %zu\n", count_q32,
              count_q8, q32_flat, q8_flat, q32_other_error, q8_other_error);
  std::printf("good-facet pass vs full hull alone: %zu (32 sides) + %zu (8 sides) grasps compared, %zu differ\n",
              cross32.size(), cross8.size(), cross_differ);
  std::printf("%s\n%s\n", describe("GJK32 vs qhull32", agree32).c_str(), describe("GJK8 vs qhull8", agree8).c_str());
  std::printf("exact FC but qhull32 not (the 32-sided pyramid loses it): %zu of %zu\n", linearization_loss,
              linearization_known);
  std::printf("ns per grasp (thread CPU time, this run): filter %.0f, filter report %.0f, exact %.0f, GJK32 %.0f, "
              "GJK8 %.0f; qhull full hull alone (uniform samples of %zu and %zu): qhull32 %.0f, qhull8 %.0f; the peer's "
              "decision: qhull8 on all %.0f, qhull32 good-facet pass on exact-FC sample grasps %.0f, qhull32 where "
              "neither implied nor proved %.0f\n",
              ns_filter, ns_report, ns_exact, ns_gjk32, ns_gjk8, sample32.size(), cross8.size(), ns_qhull32_full,
              ns_qhull8_full, ns_qhull8, ns_qhull32_pass, ns_qhull32_rest);
  std::printf("speed-up over the full qhull32 hull: exact %.0fx, filter %.0fx, GJK32 %.0fx; over the full qhull8 "
              "hull: exact %.0fx, filter %.0fx, GJK8 %.0fx\n",
              ns_qhull32_full / ns_exact, ns_qhull32_full / ns_filter, ns_qhull32_full / ns_gjk32,
              ns_qhull8_full / ns_exact, ns_qhull8_full / ns_filter, ns_qhull8_full / ns_gjk8);

  // Where the time goes (the CI budget): grasp generation runs on one
  // thread before evaluate(); qhull runs on `threads`.
  double qhull_cpu = 0;
  for (const std::vector<double>* s : {&sec8, &sec32, &sec32_pass, &sec8_full, &sec_refine}) {
    for (double t : *s) qhull_cpu += t;
  }
  std::printf("time: before the evaluation (meshes, grasp generation; one thread) %.1f CPU-s; evaluation %.1f s "
              "wall, %.1f CPU-s, of it qhull %.1f CPU-s on %u threads\n",
              cpu_before, wall_seconds() - wall_start, process_seconds() - cpu_before, qhull_cpu, threads);
  checks.expect(bad_status == 0, "every library call returned GRASPSPAN_STATUS_OK",
                format("%zu non-OK", bad_status));
  checks.expect(filter_vs_report == 0, "graspspan_filter equals graspspan_filter_report.passes",
                format("%zu differ", filter_vs_report));
  checks.expect(report_bad == 0, "filter-report certificates verify in long double (slack 1e-5)",
                format("%zu of %d fail", report_bad, report_checked));
  checks.expect(closure_bad == 0, "graspspan_force_closure certificates verify in long double (slack 1e-5)",
                format("%zu of %zu rejections fail", closure_bad, closure_checked));
  checks.expect(gjk_not_exact == 0, "GJK baseline (8, 32) force closure implies exact force closure",
                format("%zu violations", gjk_not_exact));
  checks.expect(exact_not_filter == 0, "exact force closure implies the filter passes",
                format("%zu violations", exact_not_filter));
  checks.expect(angle_mismatch == 0 && wrench_mismatch == 0,
                "the peer's 8-sided pyramids are nested in its 32-sided ones, bit for bit",
                format("%zu angle, %zu grasp mismatches", angle_mismatch, wrench_mismatch));
  checks.expect(nesting_violated == 0 && sample_q8_fc > 0,
                "qhull8 force closure implies qhull32 force closure (checked where both ran)",
                format("%zu violations; %zu of the %zu sample grasps qhull8 force closure", nesting_violated,
                       sample_q8_fc, sample32.size()));
  checks.expect(proof_contradicted == 0, "no rejection proved by a certificate is force closure for qhull32 or qhull8",
                format("%zu of %zu", proof_contradicted, proof_checked));
  checks.expect(q32_rejected_by_filter == 0, "no qhull32 force-closure grasp is rejected by graspspan_filter",
                format("%zu of %zu", q32_rejected_by_filter, count_q32));
  checks.expect(q32_rejected_by_exact == 0,
                "no qhull32 force-closure grasp is rejected by graspspan_force_closure",
                format("%zu of %zu", q32_rejected_by_exact, count_q32));
  checks.expect(cross_differ == 0, "the peer's good-facet pass answers as the full hull alone",
                format("%zu of %zu differ", cross_differ, cross32.size() + cross8.size()));
  checks.expect(agree32.gjk_only == 0 && agree8.gjk_only == 0,
                "GJK (8, 32) force closure implies qhull force closure on the same pyramids",
                format("%zu and %zu violations", agree8.gjk_only, agree32.gjk_only));
  checks.expect(agree32.outside_band == 0, "GJK32 and qhull32 agree outside the band |margin| <= 1e-4",
                format("%zu disagreements, %zu outside", agree32.disagreements(), agree32.outside_band));
  checks.expect(agree8.outside_band == 0, "GJK8 and qhull8 agree outside the band |margin| <= 1e-4",
                format("%zu disagreements, %zu outside", agree8.disagreements(), agree8.outside_band));
  checks.expect(count_exact * 100 >= n && (n - count_exact) * 100 >= n && count_q8 > 0 && count_q8 < items8.size(),
                "both answers are common (>= 1% each, and both seen by qhull8) so the cross-checks can fail",
                format("exact force closure %zu of %zu, qhull8 %zu of %zu", count_exact, n, count_q8, items8.size()));
}

}  // namespace harness
