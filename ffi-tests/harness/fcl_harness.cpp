// FCL harness: fingertips are spheres, moved onto the mesh with
// fcl::distance (nearest points between the sphere and a BVHModel<OBBRSS>
// of the mesh); the nearest point on the mesh is the contact and the
// direction from the sphere's centre to it the inward normal (on a face it
// is the face's inward normal, on an edge or a vertex a blend: the noisy
// normals a user really gets). Evaluated through graspspan.hpp and checked
// against the qhull peer (evaluate.cpp).
//
// Moving the sphere along the segment to its nearest point keeps that
// point nearest (the smaller ball lies inside the larger one), so one
// distance query gives the touching contact. A start inside the object is
// recognised by the nearest triangle's winding (its outward normal points
// away from the sphere, not toward it) and discarded.
#include <fcl/fcl.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "evaluate.hpp"
#include "graspspan.hpp"
#include "obj.hpp"
#include "sampling.hpp"

namespace {

using harness::Vec;
using harness::operator+;
using harness::operator-;
using harness::operator*;

struct TouchStats {
  std::size_t queries = 0, penetrating = 0, overlapping = 0, inside = 0, inconsistent = 0, dropped_grasps = 0;
};

/// One mesh as an FCL collision object, and a fingertip sphere.
class FclObject {
 public:
  FclObject(const harness::Mesh& mesh, double fingertip_radius) : mesh_(mesh), radius_(fingertip_radius) {
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> points;
    std::vector<fcl::Triangle> triangles;
    for (const Vec& v : mesh.vertices) points.emplace_back(v[0], v[1], v[2]);
    for (const auto& t : mesh.triangles) {
      triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                             static_cast<std::size_t>(t[2]));
    }
    model->beginModel();
    model->addSubModel(points, triangles);
    model->endModel();
    object_ = std::make_unique<fcl::CollisionObjectd>(model, fcl::Transform3d::Identity());
    sphere_ = std::make_shared<fcl::Sphered>(fingertip_radius);
  }

  /// Moves a fingertip starting at `centre` onto the mesh; on success writes the contact.
  bool touch(const Vec& centre, float mu, graspspan::Contact& out, TouchStats& stats) const {
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = fcl::Vector3d(centre[0], centre[1], centre[2]);
    const fcl::CollisionObjectd finger(sphere_, pose);
    fcl::DistanceRequestd request(true);
    fcl::DistanceResultd result;
    fcl::distance(object_.get(), &finger, request, result);
    ++stats.queries;
    if (!(result.min_distance > 0.0)) {  // starts touching or inside the surface
      ++stats.penetrating;
      return false;
    }
    const fcl::Vector3d& q = result.nearest_points[0];  // on the mesh (identity pose: world = model)
    const Vec point{q.x(), q.y(), q.z()};
    const Vec push = point - centre;
    // The nearest point is radius + distance from the centre and lies on triangle b1.
    const std::size_t t = static_cast<std::size_t>(result.b1);
    const Vec outward = mesh_.outward_normal(t);
    const Vec a = mesh_.vertices[static_cast<std::size_t>(mesh_.triangles[t][0])];
    const double scale = radius_ + result.min_distance;
    // FCL's sphere-triangle distance is iterative (GJK, tolerance ~1e-6), so
    // the check allows 1e-4 of the centre-to-surface distance.
    const double deviation =
        std::fmax(std::fabs(harness::norm(push) - scale), std::fabs(harness::dot(point - a, outward))) / scale;
    if (!(deviation <= 1e-4)) {
      // FCL 0.7 answers a small positive distance with meaningless points
      // when the sphere overlaps the mesh: fcl::collide tells them apart.
      fcl::CollisionRequestd overlap_request;
      fcl::CollisionResultd overlap;
      if (fcl::collide(object_.get(), &finger, overlap_request, overlap) > 0) {
        ++stats.overlapping;
      } else {
        ++stats.inconsistent;
      }
      return false;
    }
    const Vec inward = harness::normalized(push);
    if (harness::dot(inward, outward) >= 0.0) {  // the sphere sees a back face: it started inside
      ++stats.inside;
      return false;
    }
    out = graspspan::Contact{{static_cast<float>(point[0]), static_cast<float>(point[1]), static_cast<float>(point[2])},
                             {static_cast<float>(inward[0]), static_cast<float>(inward[1]), static_cast<float>(inward[2])},
                             mu};
    return true;
  }

 private:
  const harness::Mesh& mesh_;
  double radius_;
  std::unique_ptr<fcl::CollisionObjectd> object_;
  std::shared_ptr<fcl::Sphered> sphere_;
};

constexpr int kAttemptsPerFinger = 200;

/// Random layout: each fingertip starts anywhere in the bounding box grown
/// by 30% (starts inside the object are discarded).
bool random_grasp(const Vec& centre, double radius, const FclObject& object, harness::Rng& rng,
                  graspspan::Grasp& grasp, TouchStats& stats) {
  const auto mu = harness::draw_friction(rng);
  for (std::size_t k = 0; k < 4; ++k) {
    int attempt = 0;
    for (; attempt < kAttemptsPerFinger; ++attempt) {
      const Vec start = centre + Vec{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} * (0.75 * radius);
      if (object.touch(start, mu[k], grasp.contacts[k], stats)) break;
    }
    if (attempt == kAttemptsPerFinger) return false;
  }
  return true;
}

/// Surrounding layout: fingertips start on the four sides of a randomly
/// rotated tetrahedron, 0.4 to 1.2 box half-diagonals from the centre.
bool surrounding_grasp(const Vec& centre, double radius, const FclObject& object, harness::Rng& rng,
                       graspspan::Grasp& grasp, TouchStats& stats) {
  const auto mu = harness::draw_friction(rng);
  for (int attempt = 0; attempt < kAttemptsPerFinger; ++attempt) {
    const auto sides = harness::surrounding_directions(rng, 0.5);
    std::size_t k = 0;
    for (; k < 4; ++k) {
      const Vec start = centre + sides[k] * (radius * rng.uniform(0.4, 1.2));
      if (!object.touch(start, mu[k], grasp.contacts[k], stats)) break;
    }
    if (k == 4) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  harness::Options options;
  if (!harness::parse_options(argc, argv, GRASPSPAN_MODELS_DIR, options)) return 2;
  const char* names[] = {"spot.obj", "teapot.obj", "stanford-bunny.obj", "rocker-arm.obj"};
  harness::Checks checks;
  harness::Rng rng(options.seed ^ 0x9e3779b97f4a7c15ULL);
  std::vector<graspspan_grasp> grasps;
  grasps.reserve(options.grasps);
  TouchStats stats;
  std::string meshes;
  for (std::size_t m = 0; m < 4; ++m) {
    harness::Mesh mesh;
    std::string error;
    if (!harness::load_obj(options.models + "/" + names[m], mesh, error)) {
      checks.expect(false, "load mesh", error);
      return checks.finish();
    }
    Vec centre;
    double radius = 0;
    mesh.bounds(centre, radius);
    meshes += harness::format(" %s (%zu triangles)", names[m], mesh.triangles.size());
    const FclObject object(mesh, 0.02 * radius);
    const std::size_t share = options.grasps * (m + 1) / 4 - options.grasps * m / 4;
    for (std::size_t i = 0; i < share; ++i) {
      graspspan::Grasp grasp{};
      const bool ok = i % 2 == 0 ? random_grasp(centre, radius, object, rng, grasp, stats)
                                 : surrounding_grasp(centre, radius, object, rng, grasp, stats);
      if (ok) {
        grasps.push_back(grasp);
      } else {
        ++stats.dropped_grasps;
      }
    }
  }
  std::printf("fcl harness: seed %llu, fingertip radius 2%% of the box half-diagonal, meshes%s\n",
              static_cast<unsigned long long>(options.seed), meshes.c_str());
  std::printf("distance queries: %zu; discarded starts: touching %zu, overlapping (fcl::collide) %zu, inside %zu; "
              "grasps dropped %zu\n",
              stats.queries, stats.penetrating, stats.overlapping, stats.inside, stats.dropped_grasps);
  checks.expect(grasps.size() == options.grasps, "every requested grasp was generated from fcl::distance contacts",
                harness::format("%zu of %zu", grasps.size(), options.grasps));
  checks.expect(stats.inconsistent == 0,
                "FCL nearest point is radius+distance from the centre and on the reported triangle (1e-4) "
                "unless the sphere overlaps the mesh",
                harness::format("%zu of %zu queries off", stats.inconsistent, stats.queries - stats.penetrating));
  harness::evaluate("fcl", grasps, options, checks);
  return checks.finish();
}
