// A shadow volume's edges on the screen (see volume_wireframe.h).
//
// Models: the volume of Figure 1 as seen from the eye.
// Sources: the paper, Figure 1; docs/renderer.md, "Screen conventions" (Camera,
// Image, Device).
// Not emulated: nothing of 1984 (FIDELITY: a teaching view).
#include "tempus/teaching/volume_wireframe.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>

#include "tempus/teaching/teaching_views.h"

namespace tempus {

bool clipToImage(glm::dvec2& a, glm::dvec2& b, int width, int height) {
  const glm::dvec2 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  // Each side as p t <= q: left, right, top, bottom.
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x, double(width) - a.x, a.y, double(height) - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel to the side and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const glm::dvec2 start = a + t0 * d, end = a + t1 * d;
  a = start;
  b = end;
  return true;
}

DeviceSegment toDevice(const glm::dvec2& a, const glm::dvec2& b, int width, int height) {
  // Pixel X covers [X, X + 1); a point on the right or bottom edge belongs to the last pixel.
  const auto px = [&](double v, int side) { return std::clamp(int(std::floor(v)), 0, side - 1); };
  DeviceSegment s;
  s.x0 = px(a.x, width);
  s.y0 = height - 1 - px(a.y, height);
  s.x1 = px(b.x, width);
  s.y1 = height - 1 - px(b.y, height);
  return s;
}

std::vector<DeviceSegment> solidWireframe(const ConvexSolid& solid, const Camera& camera, int width,
                                          int height) {
  std::vector<DeviceSegment> out;
  std::set<std::pair<int, int>> seen;
  const double nearZ = camera.nearPlane();
  for (const ConvexSolid::Face& f : solid.faces()) {
    for (std::size_t i = 0; i < f.v.size(); ++i) {
      const int a = f.v[i], b = f.v[(i + 1) % f.v.size()];
      if (!seen.insert({std::min(a, b), std::max(a, b)}).second) continue;
      Vec3 va = camera.toView(solid.vertices()[std::size_t(a)]);
      Vec3 vb = camera.toView(solid.vertices()[std::size_t(b)]);
      if (va.z < nearZ && vb.z < nearZ) continue;  // wholly behind the near plane
      // The part in front of the near plane.
      if (va.z < nearZ || vb.z < nearZ) {
        const double t = (nearZ - va.z) / (vb.z - va.z);
        Vec3 cut = va + t * (vb - va);
        cut.z = nearZ;
        (va.z < nearZ ? va : vb) = cut;
      }
      glm::dvec2 sa = camera.toScreen(va), sb = camera.toScreen(vb);
      if (!clipToImage(sa, sb, width, height)) continue;
      out.push_back(toDevice(sa, sb, width, height));
    }
  }
  return out;
}

std::vector<DeviceSegment> pointMarker(const Vec3& world, const Camera& camera, int width,
                                       int height, int arm) {
  const Vec3 v = camera.toView(world);
  if (v.z < camera.nearPlane()) return {};
  const glm::dvec2 s = camera.toScreen(v);
  if (!(s.x >= 0.0 && s.x < width && s.y >= 0.0 && s.y < height)) return {};
  const DeviceSegment c = toDevice(s, s, width, height);
  const auto clampX = [&](int x) { return std::clamp(x, 0, width - 1); };
  const auto clampY = [&](int y) { return std::clamp(y, 0, height - 1); };
  return {{clampX(c.x0 - arm), c.y0, clampX(c.x0 + arm), c.y0},
          {c.x0, clampY(c.y0 - arm), c.x0, clampY(c.y0 + arm)}};
}

bool parseVolumesSpec(const std::string& text, std::vector<std::string>& parts,
                      std::string& error) {
  parts = splitColons(text);
  const bool blank =
      std::any_of(parts.begin(), parts.end(), [](const std::string& s) { return s.empty(); });
  if (parts.size() > 3 || blank) {
    error = "--volumes '" + text + "': expected OBJECT[:LIGHT[:POINT]]";
    return false;
  }
  return true;
}

std::optional<std::vector<DeviceSegment>> volumesWireframe(const Scene& scene,
                                                           const FrameGeometry& geometry,
                                                           const std::vector<std::string>& parts,
                                                           std::string& error) {
  if (parts.empty() || parts.size() > 3) {
    error = "--volumes: expected OBJECT[:LIGHT[:POINT]]";
    return std::nullopt;
  }
  const auto object = findObject(scene, parts[0], error);
  const auto caster = object ? findCaster(scene, geometry, *object, error) : std::nullopt;
  if (!caster) {
    error = "--volumes: " + error;
    return std::nullopt;
  }
  if (scene.volumes != VolumeMode::Paper) {
    error =
        "--volumes draws the paper's shadow volumes, not counted ones (option volumes counting)";
    return std::nullopt;
  }
  std::vector<int> lights;
  if (parts.size() >= 2) {
    const auto light = findLight(scene, parts[1], error);
    if (!light) {
      error = "--volumes: " + error;
      return std::nullopt;
    }
    lights.push_back(*light);
  } else {
    for (std::size_t l = 0; l < scene.lights.size(); ++l) lights.push_back(int(l));
  }
  std::vector<DeviceSegment> out;
  for (int l : lights) {
    const SceneLight& light = scene.lights[std::size_t(l)];
    int first = 0, last = light.n() - 1;
    if (parts.size() == 3) {
      const std::string& text = parts[2];
      char* end = nullptr;
      const double p = text.empty() ? -1.0 : std::strtod(text.c_str(), &end);
      const bool number = !text.empty() && end == text.c_str() + text.size() && std::isfinite(p);
      if (!number || p < 0.0 || p != std::floor(p) || p >= light.n()) {
        error = "--volumes: no point source '" + text + "' of light '" + light.name + "': it has " +
                std::to_string(light.n()) + " (0 to " + std::to_string(light.n() - 1) + ")";
        return std::nullopt;
      }
      first = last = int(p);
    }
    for (int k = first; k <= last; ++k) {
      const ShadowVolume& vol = geometry.solids[geometry.volumeIndex(*caster, l, k)];
      for (const DeviceSegment& s :
           solidWireframe(vol.solid, scene.camera, scene.width, scene.height)) {
        out.push_back(s);
      }
      if (!light.atInfinity()) {
        for (const DeviceSegment& s :
             pointMarker(light.points[std::size_t(k)], scene.camera, scene.width, scene.height)) {
          out.push_back(s);
        }
      }
    }
  }
  return out;
}

}  // namespace tempus
