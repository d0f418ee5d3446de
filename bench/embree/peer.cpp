#include "peer.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include <embree3/rtcore.h>   // Embree's one documented header; iwyu names its parts
#include <glm/geometric.hpp>  // glm::dot and glm::cross; iwyu names GLM's detail headers

#include "support/shadow_planes.h"

namespace bench::peer {

namespace {

using tempus::Vec3;

// Ray masks: what a primary ray sees, and what blocks a shadow ray.
constexpr unsigned MASK_DRAWN = 1u;
constexpr unsigned MASK_CASTER = 2u;

double sceneScale(const tempus::Scene& scene) { return std::max(1.0, scene.bounds.diagonal()); }

// Whether the objects' blocked counts are counted once per point source.
bool countsOnce(const tempus::Scene& scene) {
  if (scene.fusion == tempus::Fusion::Union) return true;
  int casters = 0;
  for (const tempus::SceneObject& o : scene.objects) casters += o.casts;
  return casters <= 1;
}

// Whether the face's vertices turn the same way around its normal at every corner.
bool convexFace(const surfsup::Polyhedron& mesh, std::size_t f, const Vec3& normal) {
  const auto& v = mesh.faces[f].vertices;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = mesh.vertices[std::size_t(v[i])];
    const Vec3& b = mesh.vertices[std::size_t(v[(i + 1) % n])];
    const Vec3& c = mesh.vertices[std::size_t(v[(i + 2) % n])];
    if (glm::dot(glm::cross(b - a, c - b), normal) < 0.0) return false;
  }
  return true;
}

void check(const tempus::Scene& scene) {
  if (!scene.shadows) throw std::invalid_argument("the peer traces shadows; the scene has none");
  for (const tempus::SceneObject& o : scene.objects) {
    if (o.transparent)
      throw std::invalid_argument("the peer traces opaque objects; '" + o.name +
                                  "' is transparent");
    if (o.casts && o.lightIndex >= 0)
      throw std::invalid_argument("the peer does not trace a light's casting shape ('" + o.name +
                                  "')");
    for (std::size_t f = 0; f < o.mesh.faceCount(); ++f) {
      if (!convexFace(o.mesh, f, o.planes[f].normal))
        throw std::invalid_argument("the peer fans faces into triangles; face " +
                                    std::to_string(f) + " of '" + o.name + "' is not convex");
    }
  }
}

}  // namespace

void FrameCounts::resize(int w, int h, int l) {
  width = w;
  height = h;
  lights = l;
  object.assign(pixels(), -1);
  face.assign(pixels(), -1);
  P.assign(pixels(), Vec3(0.0));
  blocked.assign(pixels() * std::size_t(l), 0u);
}

void RecordsSink::beginFrame(const tempus::Scene& scene, const std::vector<tempus::BoxPlace>&) {
  m_out.resize(scene.width, scene.height, int(scene.lights.size()));
}

void RecordsSink::deliver(const tempus::BoxPlace& place, const tempus::BufferBox& box) {
  const std::size_t pixels = m_out.pixels();
  for (int y = place.rect.y0; y < place.rect.y1; ++y) {
    for (int x = place.rect.x0; x < place.rect.x1; ++x) {
      const std::size_t i = box.index(x, y);
      const std::size_t p = std::size_t(y) * std::size_t(m_out.width) + std::size_t(x);
      m_out.object[p] = box.object[i];
      m_out.face[p] = box.face[i];
      m_out.P[p] = box.P[i];
      for (int l = 0; l < box.lights; ++l) {
        const std::size_t r = box.record(l, i);
        m_out.blocked[std::size_t(l) * pixels + p] =
            box.object[i] >= 0 && (box.flags[r] & tempus::SF_EXISTS) ? box.darkness[r] : 0u;
      }
    }
  }
}

struct EmbreeFrame::Impl {
  const tempus::Scene& scene;
  RTCDevice device = nullptr;
  // Per object, the face of each of its triangles.
  std::vector<std::vector<int>> triangleFace;
  double offset = 0.0;
  bool packets = true;

  explicit Impl(const tempus::Scene& s) : scene(s) {}

  RTCScene build() const {
    RTCScene rs = rtcNewScene(device);
    for (std::size_t oi = 0; oi < scene.objects.size(); ++oi) {
      const tempus::SceneObject& o = scene.objects[oi];
      const unsigned mask = (o.drawn ? MASK_DRAWN : 0u) | (o.casts ? MASK_CASTER : 0u);
      if (mask == 0u) continue;
      const std::vector<int>& faces = triangleFace[oi];
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                            RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                            o.mesh.vertices.size()));
      for (std::size_t k = 0; k < o.mesh.vertices.size(); ++k) {
        v[3 * k] = float(o.mesh.vertices[k].x);
        v[3 * k + 1] = float(o.mesh.vertices[k].y);
        v[3 * k + 2] = float(o.mesh.vertices[k].z);
      }
      auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), faces.size()));
      std::size_t k = 0;
      for (const surfsup::Face& f : o.mesh.faces) {
        for (std::size_t j = 1; j + 1 < f.vertices.size(); ++j) {
          t[k++] = unsigned(f.vertices[0]);
          t[k++] = unsigned(f.vertices[j]);
          t[k++] = unsigned(f.vertices[j + 1]);
        }
      }
      rtcSetGeometryMask(g, mask);
      rtcCommitGeometry(g);
      rtcAttachGeometryByID(rs, g, unsigned(oi));
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(rs);
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE) {
      rtcReleaseScene(rs);
      throw std::runtime_error("Embree could not build the scene (error " + std::to_string(int(e)) +
                               ")");
    }
    return rs;
  }

  // The shadow ray's origin: P moved off its face (normal N) to the side `toward` points to.
  Vec3 origin(const Vec3& P, const Vec3& N, const Vec3& toward) const {
    return P + (glm::dot(N, toward) < 0.0 ? -offset : offset) * N;
  }

  // Whether the shadow ray from P to point source q or, `atInfinity`, along the ray `toward` (q
  // unused) is blocked; 1 when it is.
  std::uint32_t occluded1(RTCScene rs, RTCIntersectContext& context, const Vec3& P, const Vec3& N,
                          const Vec3& q, const Vec3& toward, bool atInfinity) const {
    const Vec3 o = origin(P, N, atInfinity ? toward : q - P);
    const Vec3 dir = atInfinity ? toward : q - o;
    RTCRay r{};
    r.org_x = float(o.x);
    r.org_y = float(o.y);
    r.org_z = float(o.z);
    r.dir_x = float(dir.x);
    r.dir_y = float(dir.y);
    r.dir_z = float(dir.z);
    r.tnear = 0.0f;
    r.tfar = atInfinity ? std::numeric_limits<float>::infinity() : 1.0f;
    r.mask = MASK_CASTER;
    rtcOccluded1(rs, &context, &r);
    return r.tfar < 0.0f ? 1u : 0u;  // Embree sets tfar to -inf when the ray is blocked
  }

  // The shadow rays from P to points[first] and up to 15 more, as one packet; how many are blocked.
  std::uint32_t occluded16(RTCScene rs, RTCIntersectContext& context, const Vec3& P, const Vec3& N,
                           const std::vector<Vec3>& points, std::size_t first) const {
    alignas(64) RTCRay16 r{};
    alignas(64) int valid[16] = {};
    const std::size_t count = std::min<std::size_t>(16, points.size() - first);
    for (std::size_t k = 0; k < count; ++k) {
      const Vec3& q = points[first + k];
      const Vec3 o = origin(P, N, q - P);
      const Vec3 dir = q - o;
      r.org_x[k] = float(o.x);
      r.org_y[k] = float(o.y);
      r.org_z[k] = float(o.z);
      r.dir_x[k] = float(dir.x);
      r.dir_y[k] = float(dir.y);
      r.dir_z[k] = float(dir.z);
      r.tnear[k] = 0.0f;
      r.tfar[k] = 1.0f;
      r.mask[k] = MASK_CASTER;
      valid[k] = -1;
    }
    rtcOccluded16(valid, rs, &context, &r);
    std::uint32_t blocked = 0;
    for (std::size_t k = 0; k < count; ++k) blocked += r.tfar[k] < 0.0f ? 1u : 0u;
    return blocked;
  }

  // Traces row y into `out`; returns the shadow rays cast.
  std::uint64_t traceRow(RTCScene rs, int y, FrameCounts& out) const {
    const tempus::Camera& cam = scene.camera;
    const Vec3 eye = cam.eye();
    const std::size_t pixels = out.pixels();
    std::uint64_t rays = 0;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int x = 0; x < out.width; ++x) {
      const std::size_t p = std::size_t(y) * std::size_t(out.width) + std::size_t(x);
      const Vec3 d = cam.rayDirection(x + 0.5, y + 0.5);  // view z 1: t is the view depth
      RTCRayHit rh{};
      rh.ray.org_x = float(eye.x);
      rh.ray.org_y = float(eye.y);
      rh.ray.org_z = float(eye.z);
      rh.ray.dir_x = float(d.x);
      rh.ray.dir_y = float(d.y);
      rh.ray.dir_z = float(d.z);
      rh.ray.tnear = float(cam.nearPlane());
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.mask = MASK_DRAWN;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(rs, &context, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      const int oi = int(rh.hit.geomID);
      const int face = triangleFace[std::size_t(oi)][rh.hit.primID];
      const Vec3 P = eye + double(rh.ray.tfar) * d;
      out.object[p] = oi;
      out.face[p] = face;
      out.P[p] = P;
      const Vec3 N = scene.objects[std::size_t(oi)].planes[std::size_t(face)].normal;
      for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        const tempus::SceneLight& light = scene.lights[l];
        std::uint32_t blocked = 0;
        if (light.atInfinity()) {
          blocked = occluded1(rs, context, P, N, P, -light.direction, true);
          ++rays;
        } else if (packets) {
          for (std::size_t k = 0; k < light.points.size(); k += 16) {
            blocked += occluded16(rs, context, P, N, light.points, k);
          }
          rays += light.points.size();
        } else {
          for (const Vec3& q : light.points) blocked += occluded1(rs, context, P, N, q, q, false);
          rays += light.points.size();
        }
        out.blocked[l * pixels + p] = blocked;
      }
    }
    return rays;
  }
};

EmbreeFrame::EmbreeFrame(const tempus::Scene& scene, int threads, Rays rays)
    : m_impl(new Impl(scene)) {
  m_impl->packets = rays == Rays::Packets;
  try {
    check(scene);
  } catch (...) {
    delete m_impl;
    throw;
  }
  const std::string config = "threads=" + std::to_string(std::max(1, threads));
  m_impl->device = rtcNewDevice(config.c_str());
  if (!m_impl->device) {
    delete m_impl;
    throw std::runtime_error("Embree: no device (" + config + ")");
  }
  for (const tempus::SceneObject& o : scene.objects) {
    std::vector<int> faces;
    for (std::size_t f = 0; f < o.mesh.faceCount(); ++f)
      for (std::size_t j = 1; j + 1 < o.mesh.faces[f].vertices.size(); ++j) faces.push_back(int(f));
    m_impl->triangleFace.push_back(std::move(faces));
  }
  m_impl->offset = OFFSET_RELATIVE * sceneScale(scene);
}

EmbreeFrame::~EmbreeFrame() {
  rtcReleaseDevice(m_impl->device);
  delete m_impl;
}

void EmbreeFrame::trace(FrameCounts& out, int threads) {
  const tempus::Scene& scene = m_impl->scene;
  out.resize(scene.width, scene.height, int(scene.lights.size()));
  RTCScene rs = m_impl->build();
  std::atomic<int> nextRow{0};
  std::atomic<std::uint64_t> rays{0};
  const auto work = [&] {
    std::uint64_t mine = 0;
    for (int y; (y = nextRow.fetch_add(1)) < out.height;) mine += m_impl->traceRow(rs, y, out);
    rays += mine;
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers) t.join();
  rtcReleaseScene(rs);
  m_shadowRays = rays;
}

Comparison compare(const tempus::Scene& scene, const FrameCounts& tempus, const FrameCounts& peer) {
  if (!countsOnce(scene))
    throw std::invalid_argument(
        "the darkness levels count point sources once each only under 'fusion union' "
        "or with one caster");
  if (tempus.width != peer.width || tempus.height != peer.height || tempus.lights != peer.lights)
    throw std::invalid_argument("the frames differ in size");
  namespace sup = tests::support;
  // The shadow-face planes of every (caster, point source), made at the first difference.
  std::optional<std::vector<sup::ShadowPlanes>> planes;
  const auto nearShadowFace = [&](const Vec3& P) {
    if (!planes) {
      planes.emplace();
      for (const tempus::SceneObject& o : scene.objects) {
        if (!o.casts) continue;
        for (const tempus::SceneLight& l : scene.lights) {
          if (l.atInfinity()) {
            planes->push_back(sup::shadowPlanesAtInfinity(o.mesh, l.direction));
            continue;
          }
          for (const Vec3& q : l.points) planes->push_back(sup::shadowPlanes(o.mesh, q));
        }
      }
    }
    const double band = EXCLUSION_RELATIVE * sceneScale(scene);
    for (const sup::ShadowPlanes& sp : *planes)
      if (sup::distanceToNearestSideFace(P, sp) < band) return true;
    return false;
  };
  Comparison c;
  const std::size_t pixels = tempus.pixels();
  for (std::size_t p = 0; p < pixels; ++p) {
    if (tempus.object[p] < 0) continue;
    ++c.cells;
    if (peer.object[p] != tempus.object[p] || peer.face[p] != tempus.face[p]) {
      ++c.seenDifferently;
      continue;
    }
    ++c.compared;
    bool shadowed = false, differs = false;
    for (int l = 0; l < tempus.lights; ++l) {
      const std::size_t r = std::size_t(l) * pixels + p;
      shadowed |= tempus.blocked[r] > 0 || peer.blocked[r] > 0;
      differs |= tempus.blocked[r] != peer.blocked[r];
    }
    c.shadowed += shadowed;
    if (!differs) continue;
    if (nearShadowFace(tempus.P[p]) || nearShadowFace(peer.P[p])) {
      ++c.onShadowFace;
      continue;
    }
    ++c.mismatches;
    for (int l = 0; l < tempus.lights && c.first.size() < 8; ++l) {
      const std::size_t r = std::size_t(l) * pixels + p;
      if (tempus.blocked[r] == peer.blocked[r]) continue;
      c.first.push_back({int(p % std::size_t(tempus.width)), int(p / std::size_t(tempus.width)), l,
                         tempus.blocked[r], peer.blocked[r]});
    }
  }
  return c;
}

}  // namespace bench::peer
