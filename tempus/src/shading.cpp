#include "tempus/shading.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <fpmath/fpmath.h>
#include <glm/geometric.hpp>

#include "tempus/lanes.h"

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
  std::vector<Vec3> ambient;   // per object
  std::vector<Vec3> perPoint;  // per light: I / n, the intensity of one of its point sources
  explicit ShadingConstants(const Scene& scene) {
    ambient.reserve(scene.objects.size());
    for (const SceneObject& o : scene.objects)
      ambient.push_back(scene.ambient * o.material.ka * o.material.colour);
    perPoint.reserve(scene.lights.size());
    for (const SceneLight& l : scene.lights) perPoint.push_back(l.intensity / double(l.n()));
  }
};

// The intensity at world point P with unit normal N on object `objectIndex`, reach[i] for light i.
Vec3 shadePoint(const ShadingConstants& k, const Scene& scene, std::size_t objectIndex,
                const Vec3& P, const Vec3& N, const LightReach* reach) {
  const SceneObject& object = scene.objects[objectIndex];
  if (object.lightIndex >= 0) return object.emission;
  const SceneMaterial& m = object.material;
  Vec3 I = k.ambient[objectIndex];  // Ia ka C
  // The vector to the eye, needed by the specular term only.
  const Vec3 E = m.specular != 0.0 ? glm::normalize(scene.camera.eye() - P) : Vec3(0.0);
  for (std::size_t li = 0; li < scene.lights.size(); ++li) {
    const SceneLight& light = scene.lights[li];
    const int n = light.n();
    if (scene.shadePerPoint && light.kind == surfsup::LightKind::Distributed &&
        reach[li].perPoint) {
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
inline void reachOf(const BufferBox& box, std::size_t l, int n, std::size_t cell,
                    LightReach& reach) {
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

void cellReach(const BufferBox& box, const Scene& scene, std::size_t cell,
               std::vector<LightReach>& out) {
  out.resize(scene.lights.size());
  for (std::size_t l = 0; l < scene.lights.size(); ++l)
    reachOf(box, l, scene.lights[l].n(), cell, out[l]);
}

namespace {

// What the four-lane path needs of each object: whether its cells take it (not a light's own
// shape, no specular term) and the diffuse factor kd C, the same product reflected() forms.
struct LaneObject {
  bool lanes = false;
  Vec3 kdC{0.0};
};

// The lights as the four-lane path reads them.
struct LaneLight {
  bool atInfinity = false;
  Vec3 toward{0.0};  // -direction, toward a source at infinity
  Vec3 position{0.0};
  Vec3 perPoint{0.0};  // I / n
  double n = 0.0;
  double c = 0.0;     // scene.c + 0, the divisor of a source at infinity
  bool grey = false;  // perPoint's three channels are the same bits
};

// The four cells' ambient terms Ia ka C, where their intensity starts, and their diffuse factors
// kd C; one object's values splat when the four cells show the same object.
void laneMaterials(const ShadingConstants& k, const std::vector<LaneObject>& objects,
                   const bool* take, const int* objectOf, lanes::Vec3x4& I, lanes::Vec3x4& kdC) {
  using namespace lanes;
  const std::size_t o0 = take[0] ? std::size_t(objectOf[0]) : 0,
                    o1 = take[1] ? std::size_t(objectOf[1]) : 0,
                    o2 = take[2] ? std::size_t(objectOf[2]) : 0,
                    o3 = take[3] ? std::size_t(objectOf[3]) : 0;
  if (o0 == o1 && o1 == o2 && o2 == o3) {
    const Vec3& a = k.ambient[o0];
    const Vec3& d = objects[o0].kdC;
    I = {splat(a.x), splat(a.y), splat(a.z)};  // Ia ka C
    kdC = {splat(d.x), splat(d.y), splat(d.z)};
  } else {
    const Vec3 &a0 = k.ambient[o0], &a1 = k.ambient[o1], &a2 = k.ambient[o2], &a3 = k.ambient[o3];
    const Vec3 &d0 = objects[o0].kdC, &d1 = objects[o1].kdC, &d2 = objects[o2].kdC,
               &d3 = objects[o3].kdC;
    I = {F64x4{a0.x, a1.x, a2.x, a3.x}, F64x4{a0.y, a1.y, a2.y, a3.y},
         F64x4{a0.z, a1.z, a2.z, a3.z}};
    kdC = {F64x4{d0.x, d1.x, d2.x, d3.x}, F64x4{d0.y, d1.y, d2.y, d3.y},
           F64x4{d0.z, d1.z, d2.z, d3.z}};
  }
}

// The four cells' darkness levels dl as doubles: double(darkness) where Sf_i exists, else 0.0,
// the value reachOf forms. Each lane's 32-bit count is offset into a signed one, converted
// exactly and offset back: every step is exact, and a count of 0 gives +0.0 as double(0u) does.
inline lanes::F64x4 darknessLevels(const std::uint8_t* f, const std::uint32_t* dk) {
  using namespace lanes;
  typedef std::uint32_t U32x4 __attribute__((vector_size(4 * sizeof(std::uint32_t))));
  typedef std::int32_t S32x4 __attribute__((vector_size(4 * sizeof(std::int32_t))));
  const U32x4 flags{f[0], f[1], f[2], f[3]};
  const U32x4 exists = (U32x4)((flags & std::uint32_t(SF_EXISTS)) != 0u);  // all ones or 0
  U32x4 d;
  std::memcpy(&d, dk, sizeof d);
  const U32x4 counted = d & exists;  // the count where Sf_i exists, else 0
  const S32x4 offset = (S32x4)(counted ^ 0x80000000u);
  return __builtin_convertvector(offset, F64x4) + splat(2147483648.0);
}

// One light's term added to the four lanes of I, at points P with normals N and diffuse factors
// kdC; `f` and `dk` are the four cells' flags and darkness for this light, `c` the scene's
// distance constant.
void addLaneLight(lanes::Vec3x4& I, const lanes::Vec3x4& P, const lanes::Vec3x4& N,
                  const lanes::Vec3x4& kdC, const LaneLight& light, double c, const std::uint8_t* f,
                  const std::uint32_t* dk) {
  using namespace lanes;
  const F64x4 zero = splat(0.0);
  Vec3x4 L;
  F64x4 divisor;
  I64x4 valid;
  if (light.atInfinity) {
    L = {splat(light.toward.x), splat(light.toward.y), splat(light.toward.z)};
    divisor = splat(light.c);
    valid = I64x4{-1, -1, -1, -1};
  } else {
    const Vec3x4 toLight{splat(light.position.x) - P.x, splat(light.position.y) - P.y,
                         splat(light.position.z) - P.z};
    const F64x4 d = lanes::sqrt(dot(toLight, toLight));  // glm::length
    valid = (I64x4)(d > zero);                           // else the light adds nothing
    L = {toLight.x / d, toLight.y / d, toLight.z / d};
    divisor = splat(c) + d;
  }
  // dl; the reach n - dl; and I_att = (I / n)(n - (n - reach)) as shadePoint and
  // attenuatedIntensity form it.
  const F64x4 dl = darknessLevels(f, dk);
  const F64x4 n = splat(light.n);
  const F64x4 lit = n - dl;
  const F64x4 factor = n - (n - lit);
  const F64x4 qx = (splat(light.perPoint.x) * factor) / divisor;
  // A light whose three channels are the same bits (a grey light) gives three equal quotients:
  // the same operations on the same operands, so one division stands for all three.
  const F64x4 qy = light.grey ? qx : (splat(light.perPoint.y) * factor) / divisor;
  const F64x4 qz = light.grey ? qx : (splat(light.perPoint.z) * factor) / divisor;
  // reflected() without a specular term: kd C (L . N) where L . N > 0, else 0.
  const F64x4 LN = dot(L, N);
  const I64x4 facing = (I64x4)(LN > zero);
  const F64x4 rx = select(facing, kdC.x * LN, zero);
  const F64x4 ry = select(facing, kdC.y * LN, zero);
  const F64x4 rz = select(facing, kdC.z * LN, zero);
  I.x = select(valid, I.x + qx * rx, I.x);
  I.y = select(valid, I.y + qy * ry, I.y);
  I.z = select(valid, I.z + qz * rz, I.z);
}

// Four neighbouring cells of the box, cells i to i + 3, shaded as shadePoint shades each: the
// same operations in the same order on each lane (lanes.h), so the same bits. `take[k]` says
// whether cell i + k is shaded here (`objectOf[k]` its object); the others are left to the caller.
// With ALL, the four cells show one object, objectOf[0], and all four are taken.
template <bool ALL>
void shadeFour(BufferBox& box, const Scene& scene, const ShadingConstants& k,
               const std::vector<LaneObject>& objects, const std::vector<LaneLight>& lights,
               std::size_t i, const bool* take, const int* objectOf) {
  using namespace lanes;
  // A lane not taken computes on an empty cell's values; its results are not stored.
  const Vec3* p = box.P.data() + i;
  const Vec3* nrm = box.N.data() + i;
  const Vec3x4 P{F64x4{p[0].x, p[1].x, p[2].x, p[3].x}, F64x4{p[0].y, p[1].y, p[2].y, p[3].y},
                 F64x4{p[0].z, p[1].z, p[2].z, p[3].z}};
  const Vec3x4 N{F64x4{nrm[0].x, nrm[1].x, nrm[2].x, nrm[3].x},
                 F64x4{nrm[0].y, nrm[1].y, nrm[2].y, nrm[3].y},
                 F64x4{nrm[0].z, nrm[1].z, nrm[2].z, nrm[3].z}};
  Vec3x4 I, kdC;
  if constexpr (ALL) {
    const Vec3& a = k.ambient[std::size_t(objectOf[0])];
    const Vec3& d = objects[std::size_t(objectOf[0])].kdC;
    I = {splat(a.x), splat(a.y), splat(a.z)};  // Ia ka C, as laneMaterials splats one object's
    kdC = {splat(d.x), splat(d.y), splat(d.z)};
  } else {
    laneMaterials(k, objects, take, objectOf, I, kdC);
  }
  const std::size_t cells = box.cells();
  const std::uint8_t* flags = box.flags.data() + i;
  const std::uint32_t* darkness = box.darkness.data() + i;
  for (std::size_t li = 0; li < lights.size(); ++li) {
    addLaneLight(I, P, N, kdC, lights[li], scene.c, flags + li * cells, darkness + li * cells);
  }
  Vec3* out = box.intensity.data() + i;
  for (int lane = 0; lane < WIDTH; ++lane) {
    if (ALL || take[lane]) out[lane] = Vec3(I.x[lane], I.y[lane], I.z[lane]);
  }
}

// The objects as the four-lane path reads them.
std::vector<LaneObject> laneObjects(const Scene& scene) {
  std::vector<LaneObject> objects(scene.objects.size());
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& object = scene.objects[o];
    objects[o].lanes = object.lightIndex < 0 && object.material.specular == 0.0;
    objects[o].kdC = object.material.kd * object.material.colour;
  }
  return objects;
}

// The lights as the four-lane path reads them; `counts` the n of each.
std::vector<LaneLight> laneLights(const Scene& scene, const ShadingConstants& k,
                                  const std::vector<int>& counts) {
  std::vector<LaneLight> lights(scene.lights.size());
  for (std::size_t l = 0; l < lights.size(); ++l) {
    const SceneLight& light = scene.lights[l];
    lights[l].atInfinity = light.atInfinity();
    lights[l].toward = -light.direction;
    lights[l].position = light.position;
    lights[l].perPoint = k.perPoint[l];
    lights[l].n = double(counts[l]);
    lights[l].c = scene.c + 0.0;
    const Vec3& q = k.perPoint[l];
    lights[l].grey = std::memcmp(&q.x, &q.y, sizeof(double)) == 0 &&
                     std::memcmp(&q.x, &q.z, sizeof(double)) == 0;
  }
  return lights;
}

}  // namespace

Vec3 shadeCell(const BufferBox& box, const Scene& scene, std::size_t cell) {
  if (box.object[cell] < 0) return Vec3(0.0);
  const ShadingConstants k(scene);
  std::vector<LightReach> reach;
  cellReach(box, scene, cell, reach);
  return shadePoint(k, scene, std::size_t(box.object[cell]), box.P[cell], box.N[cell],
                    reach.data());
}

void shadeBox(BufferBox& box, const Scene& scene) {
  const ShadingConstants k(scene);
  const std::size_t cells = box.cells();
  const std::size_t lightCount = scene.lights.size();
  std::vector<LightReach> reach(lightCount);
  std::vector<int> counts;  // n of each light
  for (const SceneLight& l : scene.lights) counts.push_back(l.n());
  // One cell as shadeCell shades it, with the frame's constants made once.
  const auto shadeOne = [&](std::size_t i) {
    if (box.object[i] < 0) {
      box.intensity[i] = Vec3(0.0);
      return;
    }
    for (std::size_t l = 0; l < lightCount; ++l) reachOf(box, l, counts[l], i, reach[l]);
    box.intensity[i] =
        shadePoint(k, scene, std::size_t(box.object[i]), box.P[i], box.N[i], reach.data());
  };
  // The four-lane path takes a light's reach as n - dl: not with transmissions kept per point
  // source, which the reach sums and per-point shading reads.
  std::size_t i = 0;
  if (!box.unionSets.hasTransmission()) {
    const std::vector<LaneObject> objects = laneObjects(scene);
    const std::vector<LaneLight> lights = laneLights(scene, k, counts);
    for (; i + lanes::WIDTH <= cells; i += lanes::WIDTH) {
      const int* ob = box.object.data() + i;
      const int first = ob[0];
      if (first >= 0 && ob[1] == first && ob[2] == first && ob[3] == first &&
          objects[std::size_t(first)].lanes) {
        // Four cells of one object, the common case: all four shaded here.
        shadeFour<true>(box, scene, k, objects, lights, i, nullptr, &first);
        continue;
      }
      bool take[lanes::WIDTH];
      int objectOf[lanes::WIDTH];
      bool any = false;
      for (int lane = 0; lane < lanes::WIDTH; ++lane) {
        const int o = box.object[i + std::size_t(lane)];
        objectOf[lane] = o;
        take[lane] = o >= 0 && objects[std::size_t(o)].lanes;
        any = any || take[lane];
      }
      if (any) shadeFour<false>(box, scene, k, objects, lights, i, take, objectOf);
      for (int lane = 0; lane < lanes::WIDTH; ++lane) {
        if (!take[lane]) shadeOne(i + std::size_t(lane));
      }
    }
  }
  for (; i < cells; ++i) shadeOne(i);
}

}  // namespace tempus
