#include "tempus/shading.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fpmath/fpmath.h>
#include <glm/geometric.hpp>

namespace tempus {

namespace {

// The diffuse and specular terms of one source seen along unit L from a surface with unit N.
// FIDELITY: the paper writes kd (L . N) + W(theta) (R . E)^n and leaves three things open, read
// here so: the object colour C ("Color ... attributes of a polygon can be accessed through the
// object pointer") multiplies the diffuse term; "W(theta) is the specular reflection coefficient
// of the material" is one constant per material, not a function of the angle; and both dot
// products are clamped at 0, the specular term vanishing with the diffuse one where L . N <= 0.
Vec3 reflected(const SceneMaterial& m, const Vec3& L, const Vec3& N, const Vec3& E) {
  const double LN = glm::dot(L, N);
  if (!(LN > 0.0)) return Vec3(0.0);  // both terms vanish where L . N <= 0
  const Vec3 diffuse = m.kd * m.colour * LN;
  if (m.specular == 0.0) return diffuse;  // W = 0: no specular term to evaluate
  const Vec3 R = 2.0 * LN * N - L;        // L mirrored about N
  const double RE = std::max(0.0, glm::dot(R, E));
  return diffuse + Vec3(m.specular * fpmath::pow(RE, m.glossiness));  // W (R . E)^glossiness
}

// What every cell of a frame shares: per object the ambient term Ia ka C, per light I / n. Each
// is the same expression the formula evaluates per cell, evaluated once, so no bit changes.
// FIDELITY: the paper's ambient term is Ia ka; the object colour C multiplies it too.
struct ShadingConstants {
  std::vector<Vec3> ambient;  // per object
  std::vector<Vec3> perPoint; // per light: I / n, the intensity of one of its point sources
  explicit ShadingConstants(const Scene& scene) {
    ambient.reserve(scene.objects.size());
    for (const SceneObject& o : scene.objects) ambient.push_back(scene.ambient * o.material.ka * o.material.colour);
    perPoint.reserve(scene.lights.size());
    for (const SceneLight& l : scene.lights) perPoint.push_back(l.intensity / double(l.n()));
  }
};

// The intensity at world point P with unit normal N on object `objectIndex`, reach[i] for light i.
Vec3 shadePoint(const ShadingConstants& k, const Scene& scene, std::size_t objectIndex, const Vec3& P,
                const Vec3& N, const LightReach* reach) {
  const SceneObject& object = scene.objects[objectIndex];
  if (object.lightIndex >= 0) return object.emission;
  const SceneMaterial& m = object.material;
  Vec3 I = k.ambient[objectIndex];  // Ia ka C
  // The vector to the eye, needed by the specular term only.
  const Vec3 E = m.specular != 0.0 ? glm::normalize(scene.camera.eye() - P) : Vec3(0.0);
  for (std::size_t li = 0; li < scene.lights.size(); ++li) {
    const SceneLight& light = scene.lights[li];
    const int n = light.n();
    if (scene.shadePerPoint && light.kind == surfsup::LightKind::Distributed && reach[li].perPoint) {
      // FIDELITY: `light-shading points` (beyond 1984) sums each illuminating point source with its
      // own direction and distance; by default a distributed light is shaded from its centroid.
      for (int p = 0; p < n; ++p) {
        const double t = reach[li].perPoint[p];
        if (t == 0.0) continue;
        const Vec3 toLight = light.points[std::size_t(p)] - P;
        const double d = glm::length(toLight);
        if (!(d > 0.0)) continue;
        I += k.perPoint[li] * t / (scene.c + d) * reflected(m, toLight / d, N, E);
      }
      continue;
    }
    Vec3 L;
    double d;
    if (light.atInfinity()) {
      L = -light.direction;  // toward the source
      d = 0.0;
    } else {
      const Vec3 toLight = light.position - P;
      d = glm::length(toLight);
      if (!(d > 0.0)) continue;
      L = toLight / d;
    }
    const Vec3 Iatt = attenuatedIntensity(k.perPoint[li], n, double(n) - reach[li].litPoints);
    I += (Iatt / (scene.c + d)) * reflected(m, L, N, E);
  }
  return I;
}

// What reaches the cell from light l of n point sources: n - dl of them, or with transparent
// casters the sum of their transmissions (kept per point source).
inline void reachOf(const BufferBox& box, std::size_t l, int n, std::size_t cell, LightReach& reach) {
  const std::size_t r = box.record(int(l), cell);
  const double dl = (box.flags[r] & SF_EXISTS) ? double(box.darkness[r]) : 0.0;
  reach.perPoint = nullptr;
  reach.litPoints = double(n) - dl;
  if (const float* t = box.unionSets.transmission(int(l))) {
    reach.perPoint = t + cell * std::size_t(n);
    double sum = 0.0;
    for (int k = 0; k < n; ++k) sum += reach.perPoint[k];
    reach.litPoints = sum;
  }
}

}  // namespace

void cellReach(const BufferBox& box, const Scene& scene, std::size_t cell, std::vector<LightReach>& out) {
  out.resize(scene.lights.size());
  for (std::size_t l = 0; l < scene.lights.size(); ++l) reachOf(box, l, scene.lights[l].n(), cell, out[l]);
}

void shadeBox(BufferBox& box, const Scene& scene) {
  const ShadingConstants k(scene);
  const std::size_t cells = box.cells();
  const std::size_t lightCount = scene.lights.size();
  std::vector<LightReach> reach(lightCount);
  std::vector<int> counts;  // n of each light
  for (const SceneLight& l : scene.lights) counts.push_back(l.n());
  for (std::size_t i = 0; i < cells; ++i) {
    if (box.object[i] < 0) {
      box.intensity[i] = Vec3(0.0);
      continue;
    }
    for (std::size_t l = 0; l < lightCount; ++l) reachOf(box, l, counts[l], i, reach[l]);
    box.intensity[i] = shadePoint(k, scene, std::size_t(box.object[i]), box.P[i], box.N[i], reach.data());
  }
}

}  // namespace tempus
