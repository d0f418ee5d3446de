#include "tempus/point_set.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>

#include <fpmath/fpmath.h>
#include <glm/geometric.hpp>

#include "tempus/random.h"

namespace tempus {

using surfsup::Polyhedron;
using surfsup::Sampling;
using Vec3 = glm::dvec3;

std::vector<int> faceCounts(const Polyhedron& shape, int n) {
  const std::size_t faces = shape.faceCount();
  std::vector<int> counts(faces, 0);
  double total = 0.0;
  for (std::size_t f = 0; f < faces; ++f) total += shape.faceArea(f);
  if (!(total > 0.0) || n <= 0) return counts;
  std::vector<double> remainder(faces, 0.0);
  int given = 0;
  for (std::size_t f = 0; f < faces; ++f) {
    const double quota = n * shape.faceArea(f) / total;
    counts[f] = int(std::floor(quota));
    remainder[f] = quota - counts[f];
    given += counts[f];
  }
  std::vector<std::size_t> order(faces);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return remainder[a] > remainder[b]; });
  for (std::size_t k = 0; given < n; ++k, ++given) ++counts[order[k % faces]];
  return counts;
}

std::pair<int, int> latticeGrid(int m, double aspect) {
  // Every factorisation r x c = m; the one whose c / r is closest to the aspect in ratio (so
  // 2:1 too wide and 1:2 too tall count alike); the first found (fewest rows) on a tie.
  int bestR = 1;
  double bestErr = INFINITY;
  for (int r = 1; r <= m; ++r) {
    if (m % r != 0) continue;
    const int c = m / r;
    const double err = std::abs(fpmath::log((double(c) / r) / aspect));
    if (err < bestErr - 1e-12) {
      bestErr = err;
      bestR = r;
    }
  }
  return {bestR, m / bestR};
}

namespace {

// A face's own 2-D frame: origin at its first vertex, u along its first edge, v = n x u.
struct FaceFrame {
  Vec3 origin{0.0}, u{0.0}, v{0.0};
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;  // the bounding rectangle
  std::vector<glm::dvec2> poly;           // the face in (u, v)
  Vec3 at(double a, double b) const { return origin + a * u + b * v; }
};

FaceFrame frameOf(const Polyhedron& shape, std::size_t f) {
  FaceFrame fr;
  const auto& idx = shape.faces[f].vertices;
  const Vec3 n = shape.faceNormal(f);
  fr.origin = shape.vertices[idx[0]];
  fr.u = glm::normalize(shape.vertices[idx[1]] - fr.origin);
  fr.v = glm::cross(n, fr.u);
  fr.u0 = fr.v0 = INFINITY;
  fr.u1 = fr.v1 = -INFINITY;
  for (int i : idx) {
    const Vec3 d = shape.vertices[i] - fr.origin;
    const glm::dvec2 q{glm::dot(d, fr.u), glm::dot(d, fr.v)};
    fr.poly.push_back(q);
    fr.u0 = std::min(fr.u0, q.x);
    fr.u1 = std::max(fr.u1, q.x);
    fr.v0 = std::min(fr.v0, q.y);
    fr.v1 = std::max(fr.v1, q.y);
  }
  return fr;
}

// Inside a convex polygon wound counter-clockwise (points on the boundary count as inside).
bool insideConvex(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) < 0.0) return false;
  }
  return true;
}

bool isConvexFace(const Polyhedron& shape, std::size_t f) {
  const auto poly = frameOf(shape, f).poly;
  const std::size_t k = poly.size();
  for (std::size_t i = 0; i < k; ++i) {
    const glm::dvec2 a = poly[i], b = poly[(i + 1) % k], c = poly[(i + 2) % k];
    if ((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x) < -1e-12) return false;
  }
  return true;
}

// A grid of cells over the face's bounding rectangle: (centre, cell size) of each kept cell.
struct GridCells {
  std::vector<glm::dvec2> origins;  // lower-left corner of each cell
  double du = 0, dv = 0;
};

GridCells latticeCells(const FaceFrame& fr, double faceArea, int m) {
  const double w = fr.u1 - fr.u0, h = fr.v1 - fr.v0;
  const double rectArea = w * h;
  GridCells cells;
  auto grid = [&](int rows, int cols) {
    GridCells g;
    g.du = w / cols;
    g.dv = h / rows;
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < cols; ++j) {
        const glm::dvec2 o{fr.u0 + j * g.du, fr.v0 + i * g.dv};
        g.origins.push_back(o);
      }
    }
    return g;
  };
  if (std::abs(rectArea - faceArea) <= 1e-9 * rectArea) {
    const auto [rows, cols] = latticeGrid(m, w / h);
    return grid(rows, cols);
  }
  // Not a rectangle: refine a grid of the rectangle's aspect until m centres fall inside, then
  // keep the m nearest the face's centroid.
  glm::dvec2 centroid{0.0};
  for (auto q : fr.poly) centroid += q;
  centroid /= double(fr.poly.size());
  for (int total = int(std::ceil(m * rectArea / faceArea));; ++total) {
    const int rows = std::max(1, int(std::lround(std::sqrt(total * h / w))));
    const int cols = std::max(1, int(std::ceil(double(total) / rows)));
    GridCells g = grid(rows, cols);
    std::vector<std::pair<double, std::size_t>> inside;
    for (std::size_t k = 0; k < g.origins.size(); ++k) {
      const glm::dvec2 c = g.origins[k] + 0.5 * glm::dvec2(g.du, g.dv);
      if (insideConvex(fr.poly, c)) inside.push_back({glm::length(c - centroid), k});
    }
    if (int(inside.size()) < m) continue;
    std::stable_sort(inside.begin(), inside.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    cells.du = g.du;
    cells.dv = g.dv;
    std::vector<std::size_t> keep;
    for (int k = 0; k < m; ++k) keep.push_back(inside[std::size_t(k)].second);
    std::sort(keep.begin(), keep.end());
    for (std::size_t k : keep) cells.origins.push_back(g.origins[k]);
    return cells;
  }
}

}  // namespace

std::optional<std::vector<Vec3>> makePointSet(const Polyhedron& shape, int n, Sampling sampling,
                                              std::uint64_t seed, std::string& error) {
  if (!(shape.area() > 0.0)) {
    error = "the light's shape has no area";
    return std::nullopt;
  }
  for (std::size_t f = 0; f < shape.faceCount(); ++f) {
    if (shape.faceArea(f) > 0.0 && !isConvexFace(shape, f)) {
      error = "face " + std::to_string(f) + " of the light's shape is not convex";
      return std::nullopt;
    }
  }
  const std::vector<int> counts = faceCounts(shape, n);
  SplitMix64 rng(seed);
  std::vector<Vec3> points;
  points.reserve(std::size_t(n));
  for (std::size_t f = 0; f < shape.faceCount(); ++f) {
    const int m = counts[f];
    if (m == 0) continue;
    const auto& idx = shape.faces[f].vertices;
    if (sampling == Sampling::Random) {
      // The face's fan and its cumulative areas.
      std::vector<double> cumulative;
      double total = 0.0;
      for (std::size_t i = 1; i + 1 < idx.size(); ++i) {
        const Vec3 &a = shape.vertices[idx[0]], &b = shape.vertices[idx[i]],
                   &c = shape.vertices[idx[i + 1]];
        total += 0.5 * glm::length(glm::cross(b - a, c - a));
        cumulative.push_back(total);
      }
      for (int k = 0; k < m; ++k) {
        const double pick = rng.uniform() * total;
        std::size_t t = 0;
        while (t + 1 < cumulative.size() && !(pick < cumulative[t])) ++t;
        const Vec3 &a = shape.vertices[idx[0]], &b = shape.vertices[idx[t + 1]],
                   &c = shape.vertices[idx[t + 2]];
        const double s = std::sqrt(rng.uniform());
        const double r2 = rng.uniform();
        points.push_back((1.0 - s) * a + s * (1.0 - r2) * b + s * r2 * c);
      }
      continue;
    }
    const FaceFrame fr = frameOf(shape, f);
    const GridCells cells = latticeCells(fr, shape.faceArea(f), m);
    for (const glm::dvec2& o : cells.origins) {
      double ju = 0.5, jv = 0.5;
      if (sampling == Sampling::Stratified) {
        // FIDELITY: stratified (jittered) sets are beyond the paper, which offers random and
        // lattice sets only; one uniform point per lattice cell.
        ju = rng.uniform();
        jv = rng.uniform();
      }
      points.push_back(fr.at(o.x + ju * cells.du, o.y + jv * cells.dv));
    }
  }
  return points;
}

}  // namespace tempus
