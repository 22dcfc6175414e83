// A minimal Wavefront OBJ reader for the harnesses: "v x y z" and
// triangular or polygonal "f" lines (polygons are fanned into triangles;
// "i/t/n" and negative indices are accepted). The meshes in models/ are
// wound so that the right-hand normal of each face points out of the
// object; outward_normal() relies on that.
#ifndef GRASPSPAN_HARNESS_OBJ_HPP
#define GRASPSPAN_HARNESS_OBJ_HPP

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace harness {

/// A point or direction in double precision.
using Vec = std::array<double, 3>;

inline Vec operator+(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec operator-(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec operator*(const Vec& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec& a) { return std::sqrt(dot(a, a)); }
/// a/|a|, or the zero vector when a is zero.
inline Vec normalized(const Vec& a) {
  const double n = norm(a);
  return n > 0.0 ? a * (1.0 / n) : Vec{0.0, 0.0, 0.0};
}

/// A triangle mesh: vertices and 0-based vertex indices of each triangle.
struct Mesh {
  std::string name;
  std::vector<Vec> vertices;
  std::vector<std::array<int, 3>> triangles;

  /// The right-hand (outward) unit normal of triangle t.
  Vec outward_normal(std::size_t t) const {
    const auto& f = triangles[t];
    const Vec& a = vertices[static_cast<std::size_t>(f[0])];
    const Vec& b = vertices[static_cast<std::size_t>(f[1])];
    const Vec& c = vertices[static_cast<std::size_t>(f[2])];
    return normalized(cross(b - a, c - a));
  }
  /// Twice the area of triangle t.
  double double_area(std::size_t t) const {
    const auto& f = triangles[t];
    const Vec& a = vertices[static_cast<std::size_t>(f[0])];
    return norm(cross(vertices[static_cast<std::size_t>(f[1])] - a,
                      vertices[static_cast<std::size_t>(f[2])] - a));
  }
  /// Centre and half-diagonal of the bounding box.
  void bounds(Vec& centre, double& radius) const {
    Vec lo = vertices.front(), hi = vertices.front();
    for (const Vec& v : vertices) {
      for (std::size_t k = 0; k < 3; ++k) {
        lo[k] = std::fmin(lo[k], v[k]);
        hi[k] = std::fmax(hi[k], v[k]);
      }
    }
    centre = (lo + hi) * 0.5;
    radius = 0.5 * norm(hi - lo);
  }
};

/// Parses one "f" index token ("7", "7/2", "7//3", "-1") into a 0-based index.
inline bool parse_index(const std::string& token, std::size_t vertex_count, int& out) {
  const std::string head = token.substr(0, token.find('/'));
  char* end = nullptr;
  const long i = std::strtol(head.c_str(), &end, 10);
  if (head.empty() || end == nullptr || *end != '\0' || i == 0) return false;
  const long n = static_cast<long>(vertex_count);
  const long zero_based = i > 0 ? i - 1 : n + i;
  if (zero_based < 0 || zero_based >= n) return false;
  out = static_cast<int>(zero_based);
  return true;
}

/// Reads path into mesh; on failure returns false with a message in error.
inline bool load_obj(const std::string& path, Mesh& mesh, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  mesh = Mesh{};
  mesh.name = path.substr(path.find_last_of('/') + 1);
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream fields(line);
    std::string tag;
    if (!(fields >> tag)) continue;
    if (tag == "v") {
      Vec v{};
      if (!(fields >> v[0] >> v[1] >> v[2]) || !std::isfinite(v[0] + v[1] + v[2])) {
        error = path + ":" + std::to_string(line_no) + ": bad vertex";
        return false;
      }
      mesh.vertices.push_back(v);
    } else if (tag == "f") {
      std::vector<int> polygon;
      std::string token;
      while (fields >> token) {
        int index = 0;
        if (!parse_index(token, mesh.vertices.size(), index)) {
          error = path + ":" + std::to_string(line_no) + ": bad face index " + token;
          return false;
        }
        polygon.push_back(index);
      }
      if (polygon.size() < 3) {
        error = path + ":" + std::to_string(line_no) + ": face with fewer than 3 vertices";
        return false;
      }
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
        mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
      }
    }
  }
  if (mesh.vertices.empty() || mesh.triangles.empty()) {
    error = path + ": no triangles";
    return false;
  }
  return true;
}

}  // namespace harness

#endif  // GRASPSPAN_HARNESS_OBJ_HPP
