// The watch for open surfaces that let light through (open_surfaces.h): a segment or ray from a
// cell to a point source against the convex pieces of each watched surface's faces.
#include "tempus/open_surfaces.h"

#include <algorithm>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "tempus/face_pieces.h"

namespace tempus {

namespace {

// Light passes through it: open, not casting, and not told `casts off`. A light's own shape is
// left out: it never blocks its own point sources, and an open one can never cast.
bool watched(const SceneObject& o) {
  return !o.closed && !o.casts && !o.castsGiven && o.lightIndex < 0;
}

}  // namespace

OpenSurfaceWatch::OpenSurfaceWatch(const Scene& scene) : m_scene(&scene) {
  if (!scene.shadows) return;
  for (const SceneLight& l : scene.lights) {
    const int step = std::max(1, (l.n() + SAMPLE_POINTS - 1) / SAMPLE_POINTS);
    for (int k = 0; k < l.n(); k += step) {
      Source s;
      s.atInfinity = l.atInfinity();
      s.position = l.points[std::size_t(k)];
      s.toSource = -l.direction;
      m_sources.push_back(s);
    }
  }
  m_tolerance = 1e-9 * std::max(1.0, scene.bounds.diagonal());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    if (!watched(o)) continue;
    Surface surface;
    surface.object = int(i);
    for (std::size_t f = 0; f < o.mesh.faceCount(); ++f) {
      for (const std::vector<int>& piece : convexPieces(o.mesh, f, o.planes[f].normal)) {
        Piece p;
        p.normal = o.planes[f].normal;
        p.d = o.planes[f].d;
        for (int v : piece) p.vertices.push_back(o.mesh.vertices[std::size_t(v)]);
        for (const Vec3& v : p.vertices) p.centre += v / double(p.vertices.size());
        for (const Vec3& v : p.vertices) {
          p.radius2 = std::max(p.radius2, glm::dot(v - p.centre, v - p.centre));
        }
        for (const Source& s : m_sources) {
          const double side =
              s.atInfinity ? glm::dot(p.normal, s.toSource) : o.planes[f].distance(s.position);
          const double margin = s.atInfinity ? 1e-12 : m_tolerance;
          p.sourceSide.push_back(side);
          p.sourceAbove |= side > margin;
          p.sourceBelow |= side < -margin;
        }
        surface.pieces.push_back(std::move(p));
      }
    }
    m_surfaces.push_back(std::move(surface));
  }
}

bool OpenSurfaceWatch::crosses(const Piece& piece, std::size_t source, const Vec3& P, double sP,
                               double pixel) const {
  const Source& s = m_sources[source];
  const double side = piece.sourceSide[source];
  Vec3 X;
  if (s.atInfinity) {
    // The ray towards the source meets the plane ahead of P.
    if (!(sP > m_tolerance ? side < -1e-12 : side > 1e-12)) return false;
    X = P + (-sP / side) * s.toSource;
  } else {
    // P and the source strictly on opposite sides of the plane.
    if (!(sP > m_tolerance ? side < -m_tolerance : side > m_tolerance)) return false;
    X = P + (sP / (sP - side)) * (s.position - P);
  }
  if (glm::dot(X - piece.centre, X - piece.centre) > piece.radius2)
    return false;  // beyond its corners
  if (!(glm::length(X - P) > pixel)) return false;
  // Inside the piece, farther than the tolerance from every edge (the piece winds about its
  // normal).
  const std::size_t k = piece.vertices.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Vec3& a = piece.vertices[i];
    const Vec3 edge = piece.vertices[(i + 1) % k] - a;
    if (!(glm::dot(glm::cross(edge, X - a), piece.normal) > m_tolerance * glm::length(edge)))
      return false;
  }
  return true;
}

bool OpenSurfaceWatch::lightPassesThrough(const Surface& surface, const Vec3& P,
                                          const Vec3& N) const {
  // The width of the cell's pixel at P: its view depth over the focal length in pixels.
  const Camera& camera = m_scene->camera;
  const double pixel = glm::dot(P - camera.eye(), camera.forward()) / camera.focal();
  for (const Piece& piece : surface.pieces) {
    const double sP = glm::dot(piece.normal, P) + piece.d;
    // Nothing to cross with P on the plane, or no source beyond it from P: the common case, a
    // floor under its lights.
    if (!(sP > m_tolerance ? piece.sourceBelow : sP < -m_tolerance && piece.sourceAbove)) continue;
    for (std::size_t s = 0; s < m_sources.size(); ++s) {
      if (!crosses(piece, s, P, sP, pixel)) continue;
      const Vec3 L = m_sources[s].atInfinity ? m_sources[s].toSource : m_sources[s].position - P;
      if (glm::dot(L, N) > 0.0) return true;
    }
  }
  return false;
}

void OpenSurfaceWatch::watchCell(const Vec3& P, const Vec3& N, int object) {
  for (Surface& surface : m_surfaces) {
    if (surface.seen || surface.object == object) continue;
    surface.seen = lightPassesThrough(surface, P, N);
  }
}

void OpenSurfaceWatch::deliver(const BoxPlace&, const BufferBox& box) {
  if (m_surfaces.empty()) return;
  const auto first = [](int from) {
    return from + (SAMPLE_STRIDE - from % SAMPLE_STRIDE) % SAMPLE_STRIDE;
  };
  for (int y = first(box.rect.y0); y < box.rect.y1; y += SAMPLE_STRIDE) {
    for (int x = first(box.rect.x0); x < box.rect.x1; x += SAMPLE_STRIDE) {
      const std::size_t i = box.index(x, y);
      if (box.object[i] >= 0) watchCell(box.P[i], box.N[i], box.object[i]);
    }
  }
}

std::vector<int> OpenSurfaceWatch::passedThrough() const {
  std::vector<int> out;
  for (const Surface& s : m_surfaces) {
    if (s.seen) out.push_back(s.object);
  }
  return out;
}

void OpenSurfaceWatch::report(surfsup::Diagnostics& out) const {
  for (const Surface& s : m_surfaces) {
    if (!s.seen) continue;
    const SceneObject& o = m_scene->objects[std::size_t(s.object)];
    // Pasted back faces make one flat part per convex piece; the paper's volumes take only one.
    const bool counting = s.pieces.size() > 1 && m_scene->volumes == VolumeMode::Paper;
    out.note(o.where,
             "light passes through the open surface '" + o.name +
                 "', which casts no shadow unless asked: to make it cast, give its instance "
                 "'casts on' with 'option open-casters paste'" +
                 (counting ? std::string(" and 'option volumes counting'") : std::string()) +
                 ", or make it a closed solid (a thin box)");
  }
}

}  // namespace tempus
