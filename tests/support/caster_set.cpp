// Preparing caster polygons for the ray caster: plane, in-plane frame, counter-clockwise loop,
// edge normals and bounding box, computed once per polygon.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "support/raycast.h"

namespace tests::support {
namespace {

// Vertices closer than this fraction of the polygon's diagonal are one vertex.
constexpr double DUPLICATE_REL = 1e-12;
// A polygon whose area is below this fraction of its squared diagonal has no interior.
constexpr double AREA_REL = 1e-14;

double maxAbs(const glm::dvec3& p) {
  return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
}

// Whether the polygon could be prepared; fills `out`.
bool prepare(const Polygon& in, std::size_t index, PreparedPolygon& out) {
  if (in.v.size() < 3) return false;
  glm::dvec3 lo = in.v[0];
  glm::dvec3 hi = in.v[0];
  for (const glm::dvec3& p : in.v) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double diag = glm::length(hi - lo);
  if (!(diag > 0.0)) return false;

  // Drop consecutive duplicates, the closing one included.
  std::vector<glm::dvec3> v;
  for (const glm::dvec3& p : in.v) {
    if (v.empty() || glm::length(p - v.back()) > DUPLICATE_REL * diag) v.push_back(p);
  }
  while (v.size() > 1 && glm::length(v.front() - v.back()) <= DUPLICATE_REL * diag) v.pop_back();
  if (v.size() < 3) return false;
  out.vertices = v;

  // Newell's normal and the plane through the vertex mean.
  glm::dvec3 n{0.0};
  glm::dvec3 mean{0.0};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const glm::dvec3& a = v[i];
    const glm::dvec3& b = v[(i + 1) % v.size()];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
    mean += a;
  }
  const double twiceArea = glm::length(n);
  if (!(0.5 * twiceArea > AREA_REL * diag * diag)) return false;
  out.normal = n / twiceArea;
  out.origin = mean / double(v.size());
  out.offset = -glm::dot(out.normal, out.origin);
  for (const glm::dvec3& p : v) {
    if (std::abs(glm::dot(out.normal, p) + out.offset) > PLANARITY_REL * diag) {
      throw std::invalid_argument("caster polygon " + std::to_string(index) +
                                  " is not planar: a vertex lies off its plane by more than " +
                                  std::to_string(PLANARITY_REL) + " of its diagonal");
    }
  }

  // An orthonormal in-plane frame from the axis least aligned with the normal.
  const glm::dvec3 an = glm::abs(out.normal);
  const glm::dvec3 axis = an.x <= an.y && an.x <= an.z ? glm::dvec3(1, 0, 0)
                          : an.y <= an.z               ? glm::dvec3(0, 1, 0)
                                                       : glm::dvec3(0, 0, 1);
  out.u = glm::normalize(glm::cross(out.normal, axis));
  out.w = glm::cross(out.normal, out.u);

  out.loop.clear();
  for (const glm::dvec3& p : v) {
    const glm::dvec3 d = p - out.origin;
    out.loop.emplace_back(glm::dot(d, out.u), glm::dot(d, out.w));
  }
  // Newell's normal makes the loop counter-clockwise in (u, w); a slightly non-planar polygon
  // could still disagree, so make sure.
  double area2 = 0.0;
  for (std::size_t i = 0; i < out.loop.size(); ++i) {
    const glm::dvec2& a = out.loop[i];
    const glm::dvec2& b = out.loop[(i + 1) % out.loop.size()];
    area2 += a.x * b.y - a.y * b.x;
  }
  if (area2 < 0.0) std::reverse(out.loop.begin(), out.loop.end());

  const std::size_t k = out.loop.size();
  out.edgeInward.resize(k);
  out.edgeOffset.resize(k);
  out.edgeLength.resize(k);
  out.convex = true;
  for (std::size_t i = 0; i < k; ++i) {
    const glm::dvec2& a = out.loop[i];
    const glm::dvec2& b = out.loop[(i + 1) % k];
    const glm::dvec2& c = out.loop[(i + 2) % k];
    const double len = glm::length(b - a);
    const glm::dvec2 e = (b - a) / len;
    out.edgeInward[i] = glm::dvec2(-e.y, e.x);
    out.edgeOffset[i] = glm::dot(out.edgeInward[i], a);
    out.edgeLength[i] = len;
    // A right turn anywhere (beyond rounding; collinear vertices are fine) makes it non-convex.
    const glm::dvec2 f = c - b;
    if ((b - a).x * f.y - (b - a).y * f.x < -AREA_REL * diag * diag) out.convex = false;
  }
  out.lo = lo;
  out.hi = hi;
  return true;
}

}  // namespace

CasterSet::CasterSet(const std::vector<Polygon>& polygons) {
  // Dense solid indices in the order of the ids.
  std::map<int, int> solidIndex;
  for (const Polygon& p : polygons) {
    if (p.solid >= 0) solidIndex.emplace(p.solid, 0);
  }
  int next = 0;
  for (auto& [id, index] : solidIndex) index = next++;
  m_solids.resize(solidIndex.size());

  glm::dvec3 lo{0.0};
  glm::dvec3 hi{0.0};
  bool any = false;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    PreparedPolygon p;
    if (!prepare(polygons[i], i, p)) {
      ++m_dropped;
      continue;
    }
    if (polygons[i].solid >= 0) {
      p.solid = solidIndex.at(polygons[i].solid);
      m_solids[static_cast<std::size_t>(p.solid)].push_back(m_polygons.size());
    }
    lo = any ? glm::min(lo, p.lo) : p.lo;
    hi = any ? glm::max(hi, p.hi) : p.hi;
    any = true;
    m_extent = std::max({m_extent, maxAbs(p.lo), maxAbs(p.hi)});
    m_polygons.push_back(std::move(p));
  }
  if (any) m_extent = std::max(m_extent, glm::length(hi - lo));
}

}  // namespace tests::support
