#include "spectra/render/render_scene.h"

#include <embree3/rtcore.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "spectra/render/integrator.h"
#include "spectra/shapes/instance.h"

namespace spectra {

struct RenderScene::EmbreeState {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  // One Embree scene (BVH) per shapegroup, which its instances share.
  std::map<const ShapeGroup*, RTCScene> prototypes;
  std::string error;

  EmbreeState() {
    device = rtcNewDevice(nullptr);
    if (!device) throw std::runtime_error("Embree: cannot create a device");
    rtcSetDeviceErrorFunction(
        device,
        [](void* user, RTCError, const char* msg) {
          static_cast<EmbreeState*>(user)->error = msg ? msg : "unknown error";
        },
        this);
    scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  }
  ~EmbreeState() {
    for (auto& [group, prototype] : prototypes) rtcReleaseScene(prototype);
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

namespace {

// Embree user-geometry callbacks for analytic shapes.
void analytic_bounds(const RTCBoundsFunctionArguments* args) {
  const Shape* shape = static_cast<const Shape*>(args->geometryUserPtr);
  const Bounds3 b = shape->bounds();
  args->bounds_o->lower_x = b.lo.x, args->bounds_o->lower_y = b.lo.y, args->bounds_o->lower_z = b.lo.z;
  args->bounds_o->upper_x = b.hi.x, args->bounds_o->upper_y = b.hi.y, args->bounds_o->upper_z = b.hi.z;
}

Ray ray_from_embree(RTCRayN* rays, unsigned N, unsigned i) {
  Ray r;
  r.o = Vec3(RTCRayN_org_x(rays, N, i), RTCRayN_org_y(rays, N, i), RTCRayN_org_z(rays, N, i));
  r.d = Vec3(RTCRayN_dir_x(rays, N, i), RTCRayN_dir_y(rays, N, i), RTCRayN_dir_z(rays, N, i));
  r.t_min = RTCRayN_tnear(rays, N, i);
  r.t_max = RTCRayN_tfar(rays, N, i);
  return r;
}

void analytic_intersect(const RTCIntersectFunctionNArguments* args) {
  const Shape* shape = static_cast<const Shape*>(args->geometryUserPtr);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const auto t = shape->intersect(ray_from_embree(rays, args->N, i));
    if (!t) continue;
    RTCRayN_tfar(rays, args->N, i) = *t;
    RTCHitN_u(hits, args->N, i) = 0;
    RTCHitN_v(hits, args->N, i) = 0;
    RTCHitN_Ng_x(hits, args->N, i) = 0;
    RTCHitN_Ng_y(hits, args->N, i) = 0;
    RTCHitN_Ng_z(hits, args->N, i) = 1;
    RTCHitN_primID(hits, args->N, i) = args->primID;
    RTCHitN_geomID(hits, args->N, i) = args->geomID;
    RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
  }
}

void analytic_occluded(const RTCOccludedFunctionNArguments* args) {
  const Shape* shape = static_cast<const Shape*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (shape->intersect(ray_from_embree(args->ray, args->N, i)))
      RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
  }
}

}  // namespace

std::unique_ptr<Sampler> make_sampler(const SamplerSettings& s) {
  if (s.kind == SamplerSettings::Kind::Sobol) return make_sobol_sampler(s.sample_count, s.seed);
  return make_independent_sampler(s.sample_count, s.seed);
}

RenderScene::RenderScene() : embree_(std::make_unique<EmbreeState>()) {}
RenderScene::~RenderScene() = default;

namespace {

// The Embree geometry of a mesh or an analytic shape (committed, not attached).
RTCGeometry new_geometry(RTCDevice dev, const Shape& shape) {
  RTCGeometry geom;
  if (const TriangleMesh* mesh = shape.mesh()) {
    geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Shared buffers: Embree reads the shape's own arrays (vertex buffers need 16 bytes of
    // padding past the end for SSE loads, hence the copy into a padded buffer).
    float* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh->positions.size()));
    for (size_t i = 0; i < mesh->positions.size(); ++i) {
      v[3 * i] = mesh->positions[i].x, v[3 * i + 1] = mesh->positions[i].y, v[3 * i + 2] = mesh->positions[i].z;
    }
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               mesh->indices.data(), 0, 3 * sizeof(uint32_t), mesh->triangle_count());
  } else {
    geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom, 1);
    rtcSetGeometryUserData(geom, const_cast<Shape*>(&shape));
    rtcSetGeometryBoundsFunction(geom, analytic_bounds, nullptr);
    rtcSetGeometryIntersectFunction(geom, analytic_intersect);
    rtcSetGeometryOccludedFunction(geom, analytic_occluded);
  }
  rtcCommitGeometry(geom);
  return geom;
}

// An Embree instance of `prototype` placed by `to_world` (committed, not attached).
RTCGeometry new_instance(RTCDevice dev, RTCScene prototype, const Transform& to_world) {
  RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(geom, prototype);
  float xfm[12];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) xfm[4 * r + c] = float(to_world.matrix()[r][c]);
  rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT3X4_ROW_MAJOR, xfm);
  rtcCommitGeometry(geom);
  return geom;
}

}  // namespace

void RenderScene::add_shape(std::shared_ptr<Shape> shape) {
  RTCDevice dev = embree_->device;
  // A group's Embree scene, made once for all its instances (the group is added before or after
  // them); its BVH is built by commit(), before the scene's.
  const auto prototype = [&](const ShapeGroup& group) {
    RTCScene& p = embree_->prototypes[&group];
    if (p) return p;
    p = rtcNewScene(dev);
    rtcSetSceneBuildQuality(p, RTC_BUILD_QUALITY_HIGH);
    for (size_t i = 0; i < group.shapes().size(); ++i) {
      RTCGeometry g = new_geometry(dev, *group.shapes()[i]);
      if (rtcAttachGeometry(p, g) != i) throw std::logic_error("Embree geometry ids out of step with a group's shapes");
      rtcReleaseGeometry(g);
    }
    return p;  // committed with the scene (commit())
  };
  RTCGeometry geom;
  bool disabled = false;
  if (const auto* group = dynamic_cast<const ShapeGroup*>(shape.get())) {
    // The group itself is not rendered: a disabled geometry keeps ids and shapes() in step.
    geom = new_instance(dev, prototype(*group), Transform());
    disabled = true;
  } else if (const auto* instance = dynamic_cast<const InstanceShape*>(shape.get())) {
    geom = new_instance(dev, prototype(instance->group()), instance->to_world());
  } else {
    geom = new_geometry(dev, *shape);
  }
  const unsigned id = rtcAttachGeometry(embree_->scene, geom);
  if (disabled) rtcDisableGeometry(geom);
  rtcReleaseGeometry(geom);
  if (id != shapes_.size()) throw std::logic_error("Embree geometry ids out of step with shapes");
  if (shape->emitter) emitters_.push_back(shape->emitter);
  shapes_.push_back(std::move(shape));
}

// The hit Embree found: a shape of the scene, or (inst_id valid) a group's shape in an instance.
void RenderScene::complete_hit(const Ray& ray, float t, unsigned inst_id, unsigned geom_id, unsigned prim, Vec2 uv,
                               SurfaceInteraction& si) const {
  if (inst_id == RTC_INVALID_GEOMETRY_ID) {
    shapes_[geom_id]->complete_hit(ray, t, prim, uv, si);
    return;
  }
  static_cast<const InstanceShape&>(*shapes_[inst_id]).complete_child_hit(ray, t, geom_id, prim, uv, si);
}

void RenderScene::add_emitter(std::shared_ptr<Emitter> emitter) {
  if (emitter->is_environment()) environment_.push_back(emitter.get());
  emitters_.push_back(std::move(emitter));
}

void RenderScene::replace_materials(std::vector<std::shared_ptr<const Bsdf>> bsdfs,
                              std::vector<std::shared_ptr<const Emitter>> area_emitters,
                              std::vector<std::shared_ptr<const Emitter>> emitters) {
  if (bsdfs.size() != shapes_.size() || area_emitters.size() != shapes_.size())
    throw std::invalid_argument("replace_materials: one bsdf and one area emitter slot per shape");
  for (size_t i = 0; i < shapes_.size(); ++i) {
    if (!bsdfs[i]) throw std::invalid_argument("replace_materials: a shape without a bsdf");
    shapes_[i]->bsdf = std::move(bsdfs[i]);
    shapes_[i]->emitter = std::move(area_emitters[i]);
  }
  emitters_ = std::move(emitters);
  environment_.clear();
  for (const auto& e : emitters_)
    if (e->is_environment()) environment_.push_back(e.get());
}

void RenderScene::commit(const CancelToken* cancel) {
  const auto start = std::chrono::steady_clock::now();
  // Embree asks its progress monitor now and then during the build and stops it when the
  // monitor returns false (the commit then fails with RTC_ERROR_CANCELLED). The groups' BVHs
  // come first: their instances' bounds need them.
  const auto build = [&](RTCScene scene) {
    if (cancel && cancel->cancelled()) return;
    rtcSetSceneProgressMonitorFunction(
        scene,
        cancel ? [](void* token, double) { return !static_cast<const CancelToken*>(token)->cancelled(); }
               : RTCProgressMonitorFunction(nullptr),
        const_cast<CancelToken*>(cancel));
    rtcCommitScene(scene);
  };
  for (auto& [group, prototype] : embree_->prototypes) build(prototype);
  build(embree_->scene);
  if (cancel && cancel->cancelled()) {
    embree_->error.clear();
    throw Cancelled();
  }
  bvh_build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!embree_->error.empty()) throw std::runtime_error("Embree: " + embree_->error);
}

std::optional<SurfaceInteraction> RenderScene::intersect(const Ray& ray) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray.org_x = ray.o.x, rh.ray.org_y = ray.o.y, rh.ray.org_z = ray.o.z;
  rh.ray.dir_x = ray.d.x, rh.ray.dir_y = ray.d.y, rh.ray.dir_z = ray.d.z;
  rh.ray.tnear = ray.t_min;
  rh.ray.tfar = ray.t_max;
  rh.ray.mask = ~0u;
  rh.ray.flags = 0;
  rh.ray.time = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
  SurfaceInteraction si;
  complete_hit(ray, rh.ray.tfar, rh.hit.instID[0], rh.hit.geomID, rh.hit.primID, Vec2(rh.hit.u, rh.hit.v), si);
  return si;
}

bool RenderScene::occluded(const Ray& ray) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  r.org_x = ray.o.x, r.org_y = ray.o.y, r.org_z = ray.o.z;
  r.dir_x = ray.d.x, r.dir_y = ray.d.y, r.dir_z = ray.d.z;
  r.tnear = ray.t_min;
  r.tfar = ray.t_max;
  r.mask = ~0u;
  r.flags = 0;
  r.time = 0;
  rtcOccluded1(embree_->scene, &ctx, &r);
  return r.tfar < 0;
}

void RenderScene::intersect_packet(const Ray* rays, const bool* active, std::optional<SurfaceInteraction>* hits) const {
  alignas(32) int valid[kRayPacketSize];
  alignas(32) RTCRayHit8 rh;
  for (int i = 0; i < kRayPacketSize; ++i) {
    valid[i] = active[i] ? -1 : 0;
    const Ray& ray = rays[i];
    rh.ray.org_x[i] = ray.o.x, rh.ray.org_y[i] = ray.o.y, rh.ray.org_z[i] = ray.o.z;
    rh.ray.dir_x[i] = ray.d.x, rh.ray.dir_y[i] = ray.d.y, rh.ray.dir_z[i] = ray.d.z;
    rh.ray.tnear[i] = ray.t_min;
    rh.ray.tfar[i] = ray.t_max;
    rh.ray.mask[i] = ~0u;
    rh.ray.flags[i] = 0;
    rh.ray.time[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcIntersect8(valid, embree_->scene, &ctx, &rh);
  for (int i = 0; i < kRayPacketSize; ++i) {
    if (!active[i]) continue;
    if (rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
      hits[i].reset();
      continue;
    }
    complete_hit(rays[i], rh.ray.tfar[i], rh.hit.instID[0][i], rh.hit.geomID[i], rh.hit.primID[i],
                 Vec2(rh.hit.u[i], rh.hit.v[i]), hits[i].emplace());
  }
}

void RenderScene::occluded_packet(const Ray* rays, const bool* active, bool* occluded) const {
  alignas(32) int valid[kRayPacketSize];
  alignas(32) RTCRay8 r;
  for (int i = 0; i < kRayPacketSize; ++i) {
    valid[i] = active[i] ? -1 : 0;
    const Ray& ray = rays[i];
    r.org_x[i] = ray.o.x, r.org_y[i] = ray.o.y, r.org_z[i] = ray.o.z;
    r.dir_x[i] = ray.d.x, r.dir_y[i] = ray.d.y, r.dir_z[i] = ray.d.z;
    r.tnear[i] = ray.t_min;
    r.tfar[i] = ray.t_max;
    r.mask[i] = ~0u;
    r.flags[i] = 0;
    r.time[i] = 0;
  }
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcOccluded8(valid, embree_->scene, &ctx, &r);
  for (int i = 0; i < kRayPacketSize; ++i)
    if (active[i]) occluded[i] = r.tfar[i] < 0;
}

size_t RenderScene::triangle_count() const {
  size_t n = 0;
  for (const auto& s : shapes_) {
    if (s->mesh()) n += s->mesh()->triangle_count();
    // An instance counts its group's triangles again: what the view holds, not what is stored.
    if (const auto* instance = dynamic_cast<const InstanceShape*>(s.get()))
      for (const auto& child : instance->group().shapes())
        if (child->mesh()) n += child->mesh()->triangle_count();
  }
  return n;
}

}  // namespace spectra
