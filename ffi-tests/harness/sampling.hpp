// Random sampling shared by the harnesses: a seeded generator (the same
// numbers on every platform: no std:: distributions, whose algorithms are
// implementation-defined), directions, grasp layouts and friction.
#ifndef GRASPSPAN_HARNESS_SAMPLING_HPP
#define GRASPSPAN_HARNESS_SAMPLING_HPP

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "obj.hpp"

namespace harness {

/// pi (M_PI is not standard C++).
constexpr double kPi = 3.14159265358979323846;

/// Uniform numbers from a 64-bit Mersenne twister (fixed seed per run).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n).
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(uniform() * static_cast<double>(n)) % n; }
  /// A uniformly distributed unit vector.
  Vec unit() {
    const double z = uniform(-1.0, 1.0);
    const double phi = uniform(0.0, 2.0 * kPi);
    const double r = std::sqrt(std::fmax(0.0, 1.0 - z * z));
    return {r * std::cos(phi), r * std::sin(phi), z};
  }

 private:
  std::mt19937_64 engine_;
};

/// The default half-angle, the paper's: 10 degrees, mu = tan(10°).
inline double default_mu() { return std::tan(10.0 * kPi / 180.0); }

/// Friction of the four contacts of one grasp: half the grasps use the
/// default half-angle of 10°, the rest one mu drawn log-uniformly from
/// [0.05, 1.5], and one grasp in ten gives each contact its own mu.
inline std::array<float, 4> draw_friction(Rng& rng) {
  const double pick = rng.uniform();
  std::array<float, 4> mu{};
  if (pick < 0.5) {
    mu.fill(static_cast<float>(default_mu()));
  } else if (pick < 0.9) {
    mu.fill(static_cast<float>(0.05 * std::pow(30.0, rng.uniform())));
  } else {
    for (float& m : mu) m = static_cast<float>(0.05 * std::pow(30.0, rng.uniform()));
  }
  return mu;
}

/// Four approach directions around an object: the vertices of a randomly
/// rotated regular tetrahedron, each tilted by up to `jitter` (a length in
/// the tangent plane; 0.5 is about 27°). Fingers coming from these sides
/// are the layouts a planner tries; they give force closure often.
inline std::array<Vec, 4> surrounding_directions(Rng& rng, double jitter) {
  const double s = 1.0 / std::sqrt(3.0);
  std::array<Vec, 4> d = {Vec{s, s, s}, Vec{s, -s, -s}, Vec{-s, s, -s}, Vec{-s, -s, s}};
  // A uniform random rotation from a uniform unit quaternion (Shoemake).
  const double u1 = rng.uniform(), u2 = rng.uniform(0.0, 2.0 * kPi), u3 = rng.uniform(0.0, 2.0 * kPi);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double w = a * std::sin(u2), x = a * std::cos(u2), y = b * std::sin(u3), z = b * std::cos(u3);
  const std::array<Vec, 3> rot = {Vec{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                                  Vec{2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                                  Vec{2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  for (Vec& v : d) {
    Vec r{dot(rot[0], v), dot(rot[1], v), dot(rot[2], v)};
    Vec tilt = rng.unit();
    tilt = tilt - r * dot(tilt, r);
    v = normalized(r + normalized(tilt) * (jitter * rng.uniform()));
  }
  return d;
}

/// Area-weighted random points on a mesh.
class SurfaceSampler {
 public:
  explicit SurfaceSampler(const Mesh& mesh) : mesh_(mesh) {
    double total = 0.0;
    cumulative_.reserve(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      total += mesh.double_area(t);
      cumulative_.push_back(total);
    }
  }
  /// A random triangle (probability proportional to area) and a uniform
  /// point on it.
  void draw(Rng& rng, std::size_t& triangle, Vec& point) const {
    const double target = rng.uniform() * cumulative_.back();
    triangle = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), target) -
                                        cumulative_.begin());
    triangle = std::min(triangle, cumulative_.size() - 1);
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const auto& f = mesh_.triangles[triangle];
    const Vec& a = mesh_.vertices[static_cast<std::size_t>(f[0])];
    const Vec& b = mesh_.vertices[static_cast<std::size_t>(f[1])];
    const Vec& c = mesh_.vertices[static_cast<std::size_t>(f[2])];
    point = a + (b - a) * u + (c - a) * v;
  }

 private:
  const Mesh& mesh_;
  std::vector<double> cumulative_;
};

}  // namespace harness

#endif  // GRASPSPAN_HARNESS_SAMPLING_HPP
