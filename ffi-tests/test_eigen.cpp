// Strided batches read in place from Eigen matrices (no copy into
// graspspan_grasp): positions as a column-major 3 x 4N Matrix3Xf (one
// column per contact), normals as a column-major 4N x 3 MatrixX3f (one row
// per contact, so x, y and z are 4N floats apart), mu as a row-major N x 4
// matrix, and an Eigen::Map with an outer stride over a padded buffer.
// Every answer must equal the graspspan_grasp batch on the same grasps.
// Usage: test_eigen DATA_DIR. Ends with "N passed, M failed".
#include <Eigen/Core>
#include <graspspan.hpp>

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

// Field by field: the padding after force_closure is unspecified.
inline bool same_closure(const graspspan::Closure& a, const graspspan::Closure& b) {
  auto eq = [](const graspspan::Vec3& u, const graspspan::Vec3& v) { return u.x == v.x && u.y == v.y && u.z == v.z; };
  return a.force_closure == b.force_closure && eq(a.certificate_force, b.certificate_force) &&
         eq(a.certificate_torque, b.certificate_torque) && eq(a.certificate_origin, b.certificate_origin);
}


using RowMajorX4f = Eigen::Matrix<float, Eigen::Dynamic, 4, Eigen::RowMajor>;

struct Expected {
  std::unique_ptr<bool[]> passes;
  std::vector<graspspan::Closure> closures;
  graspspan::BatchStatus filter;
  graspspan::BatchStatus closure;
};

Expected expected_of(const std::vector<graspspan::Grasp>& g) {
  Expected e{std::unique_ptr<bool[]>(new bool[g.size() + 1]()), std::vector<graspspan::Closure>(g.size()),
             {GRASPSPAN_STATUS_OK, 0}, {GRASPSPAN_STATUS_OK, 0}};
  e.filter = graspspan::filter_batch_indexed(g, graspspan::Span<bool>(e.passes.get(), g.size()));
  e.closure = graspspan::force_closure_batch(g, e.closures);
  return e;
}

void compare(const char* what, const Expected& e, const graspspan::StridedGrasps& layout, std::size_t n) {
  std::unique_ptr<bool[]> passes(new bool[n + 1]());
  std::vector<graspspan::Closure> closures(n);
  const auto f = graspspan::filter_batch_strided(layout, graspspan::Span<bool>(passes.get(), n));
  const auto c = graspspan::force_closure_batch_strided(layout, closures);
  check(f.status == e.filter.status && f.first_error_index == e.filter.first_error_index, what, 0);
  check(c.status == e.closure.status && c.first_error_index == e.closure.first_error_index, what, 1);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < n; ++i) {
    wrong += passes[i] != e.passes[i];
    wrong += !same_closure(closures[i], e.closures[i]);
  }
  check(wrong == 0, what, static_cast<long>(wrong));
}

void test_layouts(const char* what, const std::vector<graspspan::Grasp>& g) {
  const std::size_t n = g.size();
  const Eigen::Index contacts = static_cast<Eigen::Index>(4 * n);
  Eigen::Matrix3Xf positions(3, contacts);
  Eigen::MatrixX3f normals(contacts, 3);
  RowMajorX4f mu(static_cast<Eigen::Index>(n), 4);
  // A padded buffer, 8 floats per contact: position, a pad, normal, mu.
  std::vector<float> padded(8 * 4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      const auto& c = g[i].contacts[k];
      const Eigen::Index col = static_cast<Eigen::Index>(4 * i) + k;
      positions.col(col) << c.position.x, c.position.y, c.position.z;
      normals.row(col) << c.normal.x, c.normal.y, c.normal.z;
      mu(static_cast<Eigen::Index>(i), k) = c.mu;
    }
  }
  Eigen::Map<Eigen::Matrix<float, 8, Eigen::Dynamic>> vertices(padded.data(), 8, contacts);
  vertices.topRows<3>() = positions;
  vertices.row(3).setConstant(std::numeric_limits<float>::quiet_NaN());  // never read
  vertices.middleRows<3>(4) = normals.transpose();
  vertices.row(7) = Eigen::Map<const Eigen::RowVectorXf>(mu.data(), contacts);

  const Expected e = expected_of(g);
  constexpr std::size_t f = sizeof(float);
  // Strides from Eigen's own accounting of its storage.
  const std::size_t normal_component = static_cast<std::size_t>(normals.outerStride()) * f;
  const std::size_t mu_row = static_cast<std::size_t>(mu.outerStride()) * f;
  const graspspan::StridedGrasps matrices{
      graspspan::strided_vec3(positions.data(), 4 * static_cast<std::size_t>(positions.outerStride()) * f,
                              static_cast<std::size_t>(positions.outerStride()) * f, f),
      graspspan::strided_vec3(normals.data(), 4 * f, f, normal_component),
      graspspan::strided_float(mu.data(), mu_row, f)};
  char label[96];
  std::snprintf(label, sizeof label, "%s: Matrix3Xf, MatrixX3f, row-major N x 4", what);
  compare(label, e, matrices, n);

  // The padded buffer through a Map with an outer stride: 32 bytes a contact.
  const Eigen::Map<const Eigen::Matrix3Xf, 0, Eigen::OuterStride<8>> p(padded.data(), 3, contacts);
  const Eigen::Map<const Eigen::Matrix3Xf, 0, Eigen::OuterStride<8>> q(padded.data() + 4, 3, contacts);
  const std::size_t contact = static_cast<std::size_t>(p.outerStride()) * f;
  const graspspan::StridedGrasps buffer{graspspan::strided_vec3(p.data(), 4 * contact, contact, f),
                                        graspspan::strided_vec3(q.data(), 4 * contact, contact, f),
                                        graspspan::strided_float(padded.data() + 7, 4 * contact, contact)};
  std::snprintf(label, sizeof label, "%s: padded buffer via Map<OuterStride<8>>", what);
  compare(label, e, buffer, n);
}

std::vector<graspspan::Grasp> grasps_of(const std::string& path) {
  graspspan_grasp* raw = nullptr;
  const std::size_t n = read_grasps(path.c_str(), &raw);
  std::vector<graspspan::Grasp> out(raw, raw + n);
  std::free(raw);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const auto grasps = grasps_of(dir + "/grasps.txt");
  const auto bad = grasps_of(dir + "/bad.txt");
  CHECK(grasps.size() == 2800 && bad.size() == 92, grasps.size());
  if (grasps.size() < 200 || bad.size() < 2) {
    std::printf("%lu passed, %lu failed\n", passed, failed + 1);
    return 1;
  }
  test_layouts("grasps.txt", grasps);
  auto mixed = std::vector<graspspan::Grasp>(grasps.begin(), grasps.begin() + 200);
  mixed[57] = bad[5];
  mixed[150] = bad[40];
  test_layouts("grasps with bad ones at 57 and 150", mixed);
  CHECK(expected_of(mixed).filter.first_error_index == 57, 0);
  std::printf("%lu passed, %lu failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
