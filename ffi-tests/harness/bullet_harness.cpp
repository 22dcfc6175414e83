// Bullet harness: contacts from ray casts on the repository's
// meshes, loaded into btBvhTriangleMeshShape and queried with
// btCollisionWorld::rayTest, evaluated through graspspan.hpp and checked
// against the qhull peer (evaluate.cpp).
//
// A finger is a ray from outside the object: the hit point is the contact
// position and the hit normal, flipped, the inward contact normal. Bullet
// reports the normal of the hit triangle facing the ray's origin, so the
// flipped normal must point along the ray (checked). A hit on a back face
// (the right-hand normal of the hit triangle points along the ray: the ray
// came in through a hole of an open mesh and touched the inside of the
// shell) is discarded and another ray is cast.
#include <btBulletCollisionCommon.h>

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

/// Records the triangle of the closest hit (the last one reported).
struct ClosestTriangle : btCollisionWorld::ClosestRayResultCallback {
  ClosestTriangle(const btVector3& from, const btVector3& to) : ClosestRayResultCallback(from, to) {}
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& r, bool normal_in_world) override {
    triangle = r.m_localShapeInfo != nullptr ? r.m_localShapeInfo->m_triangleIndex : -1;
    return ClosestRayResultCallback::addSingleResult(r, normal_in_world);
  }
  int triangle = -1;
};

/// Counters of the contact generation.
struct RayStats {
  std::size_t cast = 0, missed = 0, back_face = 0, normal_against_ray = 0, normal_not_triangle = 0;
  std::size_t dropped_grasps = 0;
};

/// One mesh in a Bullet collision world.
class BulletObject {
 public:
  explicit BulletObject(const harness::Mesh& mesh) : mesh_(mesh) {
    for (const Vec& v : mesh.vertices) {
      for (double x : v) vertices_.push_back(static_cast<btScalar>(x));
    }
    for (const auto& t : mesh.triangles) indices_.insert(indices_.end(), t.begin(), t.end());
    array_ = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangles.size()), indices_.data(), static_cast<int>(3 * sizeof(int)),
        static_cast<int>(mesh.vertices.size()), vertices_.data(), static_cast<int>(3 * sizeof(btScalar)));
    shape_ = std::make_unique<btBvhTriangleMeshShape>(array_.get(), true);
    object_.setCollisionShape(shape_.get());
    dispatcher_ = std::make_unique<btCollisionDispatcher>(&config_);
    world_ = std::make_unique<btCollisionWorld>(dispatcher_.get(), &broadphase_, &config_);
    world_->addCollisionObject(&object_);
    world_->updateAabbs();
  }
  ~BulletObject() { world_->removeCollisionObject(&object_); }
  BulletObject(const BulletObject&) = delete;
  BulletObject& operator=(const BulletObject&) = delete;

  /// Casts a ray from `from` to `to`; on a front-face hit writes the contact.
  bool contact(const Vec& from, const Vec& to, float mu, graspspan::Contact& out, RayStats& stats) const {
    const btVector3 a(static_cast<btScalar>(from[0]), static_cast<btScalar>(from[1]), static_cast<btScalar>(from[2]));
    const btVector3 b(static_cast<btScalar>(to[0]), static_cast<btScalar>(to[1]), static_cast<btScalar>(to[2]));
    ClosestTriangle hit(a, b);
    world_->rayTest(a, b, hit);
    ++stats.cast;
    if (!hit.hasHit() || hit.triangle < 0) {
      ++stats.missed;
      return false;
    }
    const btVector3 ray = (b - a).normalized();
    const btVector3 inward = -hit.m_hitNormalWorld.normalized();
    if (inward.dot(ray) <= 0) ++stats.normal_against_ray;
    const Vec outward = mesh_.outward_normal(static_cast<std::size_t>(hit.triangle));
    const double along = outward[0] * inward.x() + outward[1] * inward.y() + outward[2] * inward.z();
    if (std::fabs(along) < 0.999) ++stats.normal_not_triangle;
    if (along >= 0) {  // the outward normal points along the push: a back face
      ++stats.back_face;
      return false;
    }
    const btVector3& p = hit.m_hitPointWorld;
    out = graspspan::Contact{{p.x(), p.y(), p.z()}, {inward.x(), inward.y(), inward.z()}, mu};
    return true;
  }

 private:
  const harness::Mesh& mesh_;
  std::vector<btScalar> vertices_;
  std::vector<int> indices_;
  std::unique_ptr<btTriangleIndexVertexArray> array_;
  std::unique_ptr<btBvhTriangleMeshShape> shape_;
  btCollisionObject object_;
  btDefaultCollisionConfiguration config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  btDbvtBroadphase broadphase_;
  std::unique_ptr<btCollisionWorld> world_;
};

constexpr int kAttemptsPerFinger = 200;

/// Random layout: each finger aims from a random direction at its own
/// interior point (a random surface point pushed 1% of the box diagonal
/// inward); the first surface the ray meets is the contact.
bool random_grasp(const harness::Mesh& mesh, const harness::SurfaceSampler& surface, const BulletObject& object,
                  harness::Rng& rng, graspspan::Grasp& grasp, RayStats& stats) {
  Vec centre;
  double radius = 0;
  mesh.bounds(centre, radius);
  const auto mu = harness::draw_friction(rng);
  for (std::size_t k = 0; k < 4; ++k) {
    int attempt = 0;
    for (; attempt < kAttemptsPerFinger; ++attempt) {
      std::size_t triangle = 0;
      Vec point;
      surface.draw(rng, triangle, point);
      const Vec target = point - mesh.outward_normal(triangle) * (0.02 * radius);
      const Vec d = rng.unit();
      const Vec from = target - d * (2.0 * radius + harness::norm(target - centre));
      if (object.contact(from, target, mu[k], grasp.contacts[k], stats)) break;
    }
    if (attempt == kAttemptsPerFinger) return false;
  }
  return true;
}

/// Surrounding layout: the fingers come from the four sides of a randomly
/// rotated tetrahedron (tilted up to about 27°) toward points near the
/// centre of the bounding box.
bool surrounding_grasp(const harness::Mesh& mesh, const BulletObject& object, harness::Rng& rng,
                       graspspan::Grasp& grasp, RayStats& stats) {
  Vec centre;
  double radius = 0;
  mesh.bounds(centre, radius);
  const auto mu = harness::draw_friction(rng);
  for (int attempt = 0; attempt < kAttemptsPerFinger; ++attempt) {
    const auto sides = harness::surrounding_directions(rng, 0.5);
    std::size_t k = 0;
    for (; k < 4; ++k) {
      const Vec target = centre + rng.unit() * (0.15 * radius * rng.uniform());
      const Vec from = target + sides[k] * (3.0 * radius);
      const Vec to = target - sides[k] * radius;
      if (!object.contact(from, to, mu[k], grasp.contacts[k], stats)) break;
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
  harness::Rng rng(options.seed);
  std::vector<graspspan_grasp> grasps;
  grasps.reserve(options.grasps);
  RayStats stats;
  std::string meshes;
  for (std::size_t m = 0; m < 4; ++m) {
    harness::Mesh mesh;
    std::string error;
    if (!harness::load_obj(options.models + "/" + names[m], mesh, error)) {
      checks.expect(false, "load mesh", error);
      return checks.finish();
    }
    meshes += harness::format(" %s (%zu triangles)", names[m], mesh.triangles.size());
    const BulletObject object(mesh);
    const harness::SurfaceSampler surface(mesh);
    // An equal share of the grasps per mesh, half of each layout.
    const std::size_t share = options.grasps * (m + 1) / 4 - options.grasps * m / 4;
    for (std::size_t i = 0; i < share; ++i) {
      graspspan::Grasp grasp{};
      const bool ok = i % 2 == 0 ? random_grasp(mesh, surface, object, rng, grasp, stats)
                                 : surrounding_grasp(mesh, object, rng, grasp, stats);
      if (ok) {
        grasps.push_back(grasp);
      } else {
        ++stats.dropped_grasps;
      }
    }
  }
  std::printf("bullet harness: seed %llu, meshes%s\n", static_cast<unsigned long long>(options.seed),
              meshes.c_str());
  std::printf("rays: %zu cast, %zu missed, %zu back-face hits discarded; grasps dropped %zu\n", stats.cast,
              stats.missed, stats.back_face, stats.dropped_grasps);
  checks.expect(grasps.size() == options.grasps, "every requested grasp was generated from ray hits",
                harness::format("%zu of %zu", grasps.size(), options.grasps));
  checks.expect(stats.normal_against_ray == 0, "flipped Bullet hit normals point along the ray (into the object)",
                harness::format("%zu of %zu hits against the ray", stats.normal_against_ray,
                                stats.cast - stats.missed));
  checks.expect(stats.normal_not_triangle == 0, "Bullet hit normal is +-the hit triangle's winding normal",
                harness::format("%zu of %zu differ by more than 2.6 degrees", stats.normal_not_triangle,
                                stats.cast - stats.missed));
  harness::evaluate("bullet", grasps, options, checks);
  return checks.finish();
}
