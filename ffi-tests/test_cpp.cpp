// C++17 test through graspspan.hpp, built against the installed package
// with -Wall -Wextra -Wpedantic -Werror -fno-exceptions -fno-rtti.
// Usage: test_cpp DATA_DIR. Ends with "N passed, M failed".
#include <graspspan.hpp>

#include <array>
#include <cmath>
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
  std::printf("%lu passed, %lu failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
