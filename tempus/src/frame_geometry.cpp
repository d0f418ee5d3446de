#include "tempus/frame_geometry.h"

#include "tempus/face_pieces.h"
#include "tempus/shadow_surface.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <glm/geometric.hpp>

namespace tempus {

namespace {

// One object's vertices seen from the camera, shared by all of its faces.
struct ProjectedMesh {
  std::vector<Vec3> view;
  std::vector<glm::dvec2> screen;  // valid where view.z >= near
};

ProjectedMesh project(const Camera& camera, const std::vector<Vec3>& vertices) {
  ProjectedMesh pm;
  pm.view.reserve(vertices.size());
  pm.screen.reserve(vertices.size());
  for (const Vec3& v : vertices) {
    const Vec3 view = camera.toView(v);
    pm.view.push_back(view);
    pm.screen.push_back(view.z >= camera.nearPlane() ? camera.toScreen(view) : glm::dvec2(0.0));
  }
  return pm;
}

// The piece clipped to view depth >= near (homogeneous clipping against the near plane), as
// screen points. A cut point is computed from its edge's lower-numbered vertex so the two faces
// sharing the edge get the same bits.
std::vector<glm::dvec2> clipToNear(const Camera& camera, const ProjectedMesh& pm,
                                   const std::vector<int>& piece) {
  const double nearZ = camera.nearPlane();
  std::vector<glm::dvec2> out;
  const std::size_t k = piece.size();
  for (std::size_t i = 0; i < k; ++i) {
    const int a = piece[i], b = piece[(i + 1) % k];
    const bool ina = pm.view[std::size_t(a)].z >= nearZ, inb = pm.view[std::size_t(b)].z >= nearZ;
    if (ina) out.push_back(pm.screen[std::size_t(a)]);
    if (ina != inb) {
      const int lo = std::min(a, b), hi = std::max(a, b);
      const Vec3& vl = pm.view[std::size_t(lo)];
      const Vec3& vh = pm.view[std::size_t(hi)];
      const double t = (nearZ - vl.z) / (vh.z - vl.z);
      Vec3 cut = vl + t * (vh - vl);
      cut.z = nearZ;
      out.push_back(camera.toScreen(cut));
    }
  }
  return out;
}

std::vector<TilePolygon> tileObject(const Scene& scene, int objectIndex, PixelRect& bounds) {
  const SceneObject& o = scene.objects[std::size_t(objectIndex)];
  const Camera& camera = scene.camera;
  const ProjectedMesh pm = project(camera, o.mesh.vertices);
  std::vector<TilePolygon> out;
  for (std::size_t f = 0; f < o.mesh.faceCount(); ++f) {
    const Plane& pl = o.planes[f];
    const double facing = pl.distance(camera.eye());
    // Back faces of closed objects are culled; open surfaces are two-sided.
    if (o.closed ? !(facing > 0.0) : facing == 0.0) continue;
    const auto depth = camera.depthPlane(pl.normal, pl.d);
    if (!depth) continue;
    for (const auto& piece : convexPieces(o.mesh, f, pl.normal)) {
      TilePolygon tp;
      tp.object = objectIndex;
      tp.face = int(f);
      if (!makeScreenPolygon(clipToNear(camera, pm, piece), *depth, tp.poly)) continue;
      bounds = bounds.unite(tp.poly.bounds);
      out.push_back(std::move(tp));
    }
  }
  return out;
}

// The convex hull of the projected vertices (Andrew's monotone chain), as inward lines scaled to
// pixels.
std::vector<glm::dvec3> outlineOf(std::vector<glm::dvec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](auto a, auto b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return {};
  const auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<glm::dvec2> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const glm::dvec2 p = pass == 0 ? pts[i] : pts[pts.size() - 1 - i];
      while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0)
        hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
  }
  std::vector<glm::dvec3> lines;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const glm::dvec2 p = hull[i], q = hull[(i + 1) % hull.size()];
    const double a = -(q.y - p.y), b = q.x - p.x, len = std::sqrt(a * a + b * b);
    if (!(len > 0.0)) continue;
    lines.push_back({a / len, b / len, -(a * p.x + b * p.y) / len});
  }
  return lines;
}

VolumeOnScreen projectVolume(const Camera& camera, const ShadowVolume& vol) {
  VolumeOnScreen out;
  out.lit = vol.lit;
  const auto& verts = vol.solid.vertices();
  std::vector<glm::dvec2> screen;
  screen.reserve(verts.size());
  for (const Vec3& v : verts) {
    Vec3 view = camera.toView(v);
    // Every vertex is on or in front of the near plane up to rounding.
    view.z = std::max(view.z, camera.nearPlane());
    screen.push_back(camera.toScreen(view));
  }
  for (const ConvexSolid::Face& f : vol.solid.faces()) {
    const double facing = f.plane.distance(camera.eye());
    if (facing == 0.0) continue;  // seen edge-on: covers no pixel centre
    const auto depth = camera.depthPlane(f.plane.normal, f.plane.d);
    if (!depth) continue;
    std::vector<glm::dvec2> pts;
    pts.reserve(f.v.size());
    for (int i : f.v) pts.push_back(screen[std::size_t(i)]);
    VolumeFace vf;
    vf.front = facing > 0.0;
    vf.kind = f.tag;
    if (!makeScreenPolygon(pts, *depth, vf.poly)) continue;
    out.bounds = out.bounds.unite(vf.poly.bounds);
    out.faces.push_back(std::move(vf));
  }
  out.outline = outlineOf(screen);
  return out;
}

// The drawn objects tiled: the opaque polygons in scene order, the transparent objects' farthest
// first.
void tileObjects(const Scene& scene, FrameGeometry& g) {
  g.objectBounds.resize(scene.objects.size());
  std::vector<std::pair<double, int>> transparent;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    if (!o.drawn) continue;
    auto polys = tileObject(scene, int(i), g.objectBounds[i]);
    if (o.transparent) {
      // FIDELITY: "Transparent objects are sorted by z values": by the view depth of each
      // object's centroid, one value per object.
      transparent.push_back({scene.camera.toView(o.mesh.centroid()).z, int(i)});
      g.transparent.push_back(std::move(polys));
    } else {
      for (auto& p : polys) g.opaque.push_back(std::move(p));
    }
  }
  // Farthest first; equal depths keep scene order.
  std::vector<std::size_t> order(transparent.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return transparent[a].first > transparent[b].first;
  });
  std::vector<std::vector<TilePolygon>> sorted;
  for (std::size_t i : order) {
    g.transparentOrder.push_back(transparent[i].second);
    sorted.push_back(std::move(g.transparent[i]));
  }
  g.transparent = std::move(sorted);
}

// The shadow volume of caster `o` for one point source, on screen; `vol` gets the paper's solid
// when the volumes are the paper's.
VolumeOnScreen casterVolume(const Scene& scene, const SceneObject& o, const PointSource& ps,
                            const surfsup::Bounds& bounds, ShadowVolume& vol) {
  if (scene.volumes == VolumeMode::Counting && !o.parts.empty()) {
    // Counts add up over the parts, so the caster's count is above zero exactly where some part
    // shadows the cell.
    VolumeOnScreen vs;
    for (const CasterPart& part : o.parts) {
      SceneObject piece;
      piece.mesh = part.mesh;
      piece.planes = part.planes;
      VolumeOnScreen pv = buildCountedVolume(piece, ps, scene.camera);
      vs.bounds = vs.bounds.unite(pv.bounds);
      for (auto& f : pv.faces) vs.faces.push_back(std::move(f));
    }
    vs.lit = classifyLitFaces(o, ps);
    return vs;
  }
  if (scene.volumes == VolumeMode::Counting) return buildCountedVolume(o, ps, scene.camera);
  vol = buildShadowVolume(o, ps, bounds, scene.camera);
  return projectVolume(scene.camera, vol);
}

// Point source k of light `l` leaves the caster's faces not in vs.lit dark: counted and flagged.
void noteDarkFaces(CasterFaces& cf, const SceneObject& o, const SceneLight& l,
                   const VolumeOnScreen& vs, int k) {
  if (cf.darkCount.empty()) {
    cf.words = (l.n() + 31) / 32;
    cf.darkCount.assign(o.planes.size(), 0u);
    cf.darkBits.assign(o.planes.size() * std::size_t(cf.words), 0u);
  }
  for (std::size_t f = 0; f < o.planes.size() && f < vs.lit.size(); ++f) {
    if (vs.lit[f]) continue;
    ++cf.darkCount[f];
    cf.darkBits[f * std::size_t(cf.words) + std::size_t(k) / 32] |= 1u << (unsigned(k) % 32);
  }
}

// One volume per caster, light and point source, in that order.
void buildVolumes(const Scene& scene, const FrameOptions& options, FrameGeometry& g) {
  const surfsup::Bounds bounds = volumeBounds(scene);
  g.casterFaces.resize(g.casters.size() * scene.lights.size());
  g.volumes.reserve(g.casters.size() * g.pointsPerCaster);
  for (std::size_t ci = 0; ci < g.casters.size(); ++ci) {
    const int c = g.casters[ci];
    const SceneObject& o = scene.objects[std::size_t(c)];
    for (std::size_t li = 0; li < scene.lights.size(); ++li) {
      const SceneLight& l = scene.lights[li];
      for (int k = 0; k < l.n(); ++k) {
        PointSource ps;
        ps.atInfinity = l.atInfinity();
        ps.position = l.points[std::size_t(k)];
        ps.direction = l.direction;
        ShadowVolume vol;
        // A light's own shape never shadows that light's point sources, which lie on it.
        // FIDELITY: "The light rays emanate from the surface of the source", in all directions:
        // a light of several faces (a cube) shines through its own body, which never blocks
        // its own point sources (docs/conformance.md gives what a self-blocking one would change).
        const bool own = o.lightIndex == int(li);
        VolumeOnScreen vs = own ? VolumeOnScreen{} : casterVolume(scene, o, ps, bounds, vol);
        // Front faces first: the shadow pass notes blocked cells while rendering the back faces.
        std::stable_partition(vs.faces.begin(), vs.faces.end(),
                              [](const VolumeFace& f) { return f.front; });
        vs.object = c;
        vs.light = int(li);
        vs.point = k;
        if (own) vs.lit.assign(o.planes.size(), true);
        noteDarkFaces(g.casterFaces[ci * scene.lights.size() + li], o, l, vs, k);
        g.volumes.push_back(std::move(vs));
        if (options.keepSolids) g.solids.push_back(std::move(vol));
      }
    }
  }
}

}  // namespace

FrameGeometry prepareFrame(const Scene& scene, const FrameOptions& options) {
  FrameGeometry g;
  tileObjects(scene, g);
  if (!scene.shadows) return g;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].casts) g.casters.push_back(int(i));
  }
  for (const SceneLight& l : scene.lights) {
    g.lightOffset.push_back(g.pointsPerCaster);
    g.pointsPerCaster += std::size_t(l.n());
  }
  buildVolumes(scene, options, g);
  return g;
}

}  // namespace tempus
