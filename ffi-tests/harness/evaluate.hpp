// The evaluation both harnesses share: every grasp through the library's
// C API (filter, filter report, exact complete test, GJK baseline on 32-
// and 8-sided pyramids) and through the qhull peer on the same pyramids,
// the cross-checks between them (evaluate.cpp), and the figures (agreement counts, ns per
// grasp). Results are counted as named checks; the harness ends with
// "N passed, M failed" like the other ffi-tests.
#ifndef GRASPSPAN_HARNESS_EVALUATE_HPP
#define GRASPSPAN_HARNESS_EVALUATE_HPP

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "graspspan.h"

namespace harness {

/// Command line / environment of a harness run.
struct Options {
  /// Grasps to generate (--grasps N or GRASPSPAN_HARNESS_GRASPS; default 10^4).
  std::size_t grasps = 10000;
  /// Seed of the generator (--seed S or GRASPSPAN_HARNESS_SEED; default 1).
  std::uint64_t seed = 1;
  /// Directory of the .obj meshes (--models DIR; default the repository's models/).
  std::string models;
  /// Uniform sample of grasps on which the qhull peer runs on 32-sided
  /// pyramids, full hull alone, whatever qhull8 and the certificates say
  /// (--qhull32 K or GRASPSPAN_HARNESS_QHULL32; default 100; K >= grasps:
  /// all). It times qhull32 and checks that qhull8 force closure implies
  /// qhull32 force closure. Elsewhere qhull32 runs only where neither that
  /// implication nor a certificate proof decides (evaluate.cpp).
  std::size_t qhull32 = 100;
  /// Grasps the peer decides on 8-sided pyramids (--qhull8 K or
  /// GRASPSPAN_HARNESS_QHULL8; default all).
  std::size_t qhull8 = SIZE_MAX;
  /// Grasps of the uniform 32-sided sample where the exact test says force
  /// closure that are also decided by the good-facet pass, to check it
  /// against the full hull (25 times as many on 8 sides, full hull against
  /// the pass; GRASPSPAN_HARNESS_QHULL_CROSS; default 12).
  std::size_t qhull32_cross = 12;
  /// Threads for qhull (GRASPSPAN_HARNESS_THREADS; default 2, CI's cores).
  unsigned threads = 2;
};

/// Parses argv and the environment; false (with a message on stderr) on bad input.
bool parse_options(int argc, char** argv, const std::string& default_models, Options& out);

/// Named pass/fail checks with the closing "N passed, M failed" line.
class Checks {
 public:
  /// Records one check and prints a PASS/FAIL line with its detail.
  void expect(bool ok, const std::string& name, const std::string& detail = "");
  /// Prints "N passed, M failed"; returns the process exit code.
  int finish() const;

 private:
  int passed_ = 0;
  int failed_ = 0;
};

/// Tolerance band of the GJK-versus-qhull comparison: a disagreement is
/// explained when the qhull margin (distance from the origin to the nearest
/// hull facet, wrenches of norm <= sqrt(2)) is at most this (see evaluate.cpp).
constexpr double kAgreementBand = 1e-4;

/// Runs every grasp through the library and the qhull peer, prints the
/// figures and records the checks. `harness` names the run in the output.
void evaluate(const std::string& harness, const std::vector<graspspan_grasp>& grasps, const Options& options,
              Checks& checks);

/// printf-style formatting into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace harness

#endif  // GRASPSPAN_HARNESS_EVALUATE_HPP
