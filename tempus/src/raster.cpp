#include "tempus/raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tempus {

bool makeScreenPolygon(const std::vector<glm::dvec2>& v, const DepthPlane& depth,
                       ScreenPolygon& out) {
  const std::size_t k = v.size();
  if (k < 3) return false;
  double area2 = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const glm::dvec2 a = v[i], b = v[(i + 1) % k];
    area2 += a.x * b.y - a.y * b.x;
  }
  if (!(std::abs(area2) > 0.0) || !std::isfinite(area2)) return false;
  const double orient = area2 > 0.0 ? 1.0 : -1.0;
  out.edges.clear();
  out.depth = depth;
  double minX = std::numeric_limits<double>::infinity(), minY = minX;
  double maxX = -minX, maxY = -minX;
  bool slopesFinite = true;
  for (std::size_t i = 0; i < k; ++i) {
    const glm::dvec2 a = v[i], b = v[(i + 1) % k];
    if (a == b) continue;
    const bool forward = a.x < b.x || (a.x == b.x && a.y < b.y);
    const glm::dvec2 u = forward ? a : b, w = forward ? b : a;
    EdgeFunction e;
    e.ux = u.x;
    e.uy = u.y;
    e.A = w.x - u.x;
    e.B = w.y - u.y;
    // Walking a -> b with the polygon counter-clockwise (area2 > 0) puts the inside on the left,
    // where cross(b - a, p - a) > 0; the canonical form flips sign when a is not the first end.
    e.sign = orient * (forward ? 1.0 : -1.0);
    // The gradient of e.at is sign * (-B, A): the tie goes inside when it points to +x, or to +y
    // on a horizontal edge.
    const double gx = -e.sign * e.B, gy = e.sign * e.A;
    e.tieInside = gx > 0.0 || (gx == 0.0 && gy > 0.0);
    // The edge's function along a row is c0 + gx px: it bounds px from the left where gx > 0.
    e.slope = e.B != 0.0 ? e.A / e.B : 0.0;
    e.bindsLeft = gx > 0.0;
    slopesFinite = slopesFinite && std::isfinite(e.slope);
    out.edges.push_back(e);
    minX = std::min(minX, a.x);
    maxX = std::max(maxX, a.x);
    minY = std::min(minY, a.y);
    maxY = std::max(maxY, a.y);
  }
  if (out.edges.size() < 3) return false;
  out.moderate = std::max({std::abs(minX), std::abs(maxX), std::abs(minY), std::abs(maxY)}) <
                     SPAN_ESTIMATE_RANGE &&
                 slopesFinite;
  // Centres X + 0.5 in [minX, maxX]; clamp to a range that stays in int.
  const auto lower = [](double m) { return int(std::clamp(std::ceil(m - 0.5), -1e9, 1e9)); };
  const auto upper = [](double m) { return int(std::clamp(std::floor(m - 0.5), -1e9, 1e9)) + 1; };
  out.bounds = {lower(minX), lower(minY), upper(maxX), upper(maxY)};
  return !out.bounds.empty();
}

}  // namespace tempus
