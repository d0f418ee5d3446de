// Models: SurfsUp's checks on a polyhedral surface, which decide whether TEMPUS can render an
// object at all and whether it is a caster the paper's shadow volumes accept.
// Sources: the paper, "Conclusions" ("The method used to construct silhouettes and shadow
// volumes depends upon the objects being convex, closed surfaces") and "Crow's shadow volume"
// discussion of front and back faces, which needs an outward normal on every face.
// Not emulated: the 1984 SurfsUp's own checks are not described.
// FIDELITY: these checks and their tolerances are this project's: the ones the algorithm needs
// (docs/surfsup-format.md, "Validation").
#include "surfsup/validation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include <fpmath/fpmath.h>
#include <glm/geometric.hpp>

#include "support_tree.h"
#include "text_format.h"

namespace surfsup {

const char* checkName(Check check) {
  switch (check) {
    case Check::Finite: return "finite";
    case Check::NonDegenerate: return "non-degenerate";
    case Check::Planar: return "planar";
    case Check::Closed: return "closed";
    case Check::Outward: return "outward";
    case Check::Convex: return "convex";
  }
  return "?";
}

bool Validation::passed(Check check) const {
  switch (check) {
    case Check::Finite: return finite;
    case Check::NonDegenerate: return nonDegenerate;
    case Check::Planar: return planar;
    case Check::Closed: return closed;
    case Check::Outward: return outward;
    case Check::Convex: return convex;
  }
  return false;
}

namespace {

constexpr int CHECK_COUNT = 6;

bool isFinite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

class Checker {
 public:
  Checker(const Polyhedron& p, std::string_view subject, const ValidationTolerances& tol)
      : m_p(p), m_subject(subject) {
    const double diagonal = p.bounds().diagonal();
    m_distance = tol.relativeDistance * diagonal;
    m_area = tol.relativeArea * diagonal * diagonal;
    m_edge = tol.relativeEdge * diagonal;
    m_faceUsable.assign(p.faces.size(), true);
  }

  Validation run() {
    checkFinite();
    if (!m_v.finite) {
      // Distances and areas of non-finite points mean nothing: every geometric check fails,
      // and the finite check's messages say why.
      m_v.nonDegenerate = m_v.planar = m_v.outward = m_v.convex = false;
      checkEdges();
      m_v.outward = false;
      return finish();
    }
    checkIndices();
    for (std::size_t f = 0; f < m_p.faces.size(); ++f) {
      if (m_faceUsable[f]) checkFace(int(f));
    }
    checkEdges();
    if (m_v.closed && m_v.outward) checkVolume();
    if (!m_v.closed) m_v.outward = false;
    if (m_v.closed && !m_v.outward) {
      // Convexity is judged by the faces' outward planes; with faces wound inward it would
      // only repeat the orientation problem, so the object is simply not known to be convex.
      m_v.convex = false;
    } else {
      checkGlobalConvexity();
    }
    return finish();
  }

 private:
  void report(ValidationIssue issue) {
    const int c = int(issue.check);
    failFlag(issue.check);
    if (m_counts[c]++ < MAX_ISSUES_PER_CHECK) {
      issue.message = std::string(m_subject) + ": " + issue.message;
      m_v.issues.push_back(std::move(issue));
    }
  }
  void failFlag(Check c) {
    switch (c) {
      case Check::Finite: m_v.finite = false; break;
      case Check::NonDegenerate: m_v.nonDegenerate = false; break;
      case Check::Planar: m_v.planar = false; break;
      case Check::Closed: m_v.closed = false; break;
      case Check::Outward: m_v.outward = false; break;
      case Check::Convex: m_v.convex = false; break;
    }
  }

  Validation finish() {
    for (int c = 0; c < CHECK_COUNT; ++c) {
      if (m_counts[c] > MAX_ISSUES_PER_CHECK) {
        ValidationIssue more;
        more.check = Check(c);
        more.message = std::string(m_subject) + ": " +
                       std::to_string(m_counts[c] - MAX_ISSUES_PER_CHECK) + " more problems (" +
                       checkName(Check(c)) + ") are not listed";
        m_v.issues.push_back(std::move(more));
      }
    }
    for (const ValidationIssue& i : m_v.issues) m_v.messages.push_back(i.message);
    return std::move(m_v);
  }

  // One message for the vertices and one for the normals: a single overflow (a huge scale)
  // makes them all infinite, and a line for each would only repeat it.
  void checkFinite() {
    const auto scan = [this](const std::vector<Vec3>& points, const char* one, const char* many,
                             const char* part, bool vertex) {
      int first = -1;
      int count = 0;
      for (std::size_t i = 0; i < points.size(); ++i) {
        if (isFinite(points[i])) continue;
        if (first < 0) first = int(i);
        ++count;
      }
      if (count == 0) return;
      std::string message = std::string(one) + " " + std::to_string(first) + " " +
                            formatVec(points[std::size_t(first)]) + " has a " + part +
                            " that is not finite";
      if (count > 1) message += " (" + std::to_string(count) + " " + many + " are not finite)";
      report({Check::Finite, -1, vertex ? first : -1, -1, -1, message});
    };
    scan(m_p.vertices, "vertex", "vertices", "coordinate", true);
    scan(m_p.normals, "normal", "normals", "component", false);
  }

  void checkIndices() {
    if (m_p.faces.empty()) {
      report({Check::NonDegenerate, -1, -1, -1, -1, "the surface has no faces"});
      m_v.closed = false;  // nothing encloses anything; the message above says why
      return;
    }
    const int vertexCount = int(m_p.vertices.size());
    const int normalCount = int(m_p.normals.size());
    for (std::size_t f = 0; f < m_p.faces.size(); ++f) {
      const Face& face = m_p.faces[f];
      const std::string where = "face " + std::to_string(f);
      for (int i : face.vertices) {
        if (i < 0 || i >= vertexCount) {
          report({Check::NonDegenerate, int(f), -1, -1, -1,
                  where + " refers to vertex " + std::to_string(i) + ", but there are " +
                      std::to_string(vertexCount) + " vertices"});
          m_faceUsable[f] = false;
          break;
        }
      }
      if (!face.normals.empty() && face.normals.size() != face.vertices.size()) {
        report({Check::NonDegenerate, int(f), -1, -1, -1,
                where + " has " + std::to_string(face.normals.size()) + " normals for " +
                    std::to_string(face.vertices.size()) + " vertices"});
      }
      for (int i : face.normals) {
        if (i < 0 || i >= normalCount) {
          report({Check::NonDegenerate, int(f), -1, -1, -1,
                  where + " refers to normal " + std::to_string(i) + ", but there are " +
                      std::to_string(normalCount) + " normals"});
          break;
        }
      }
    }
  }

  // A face that fails one of these steps is reported once and left out of the checks after it.
  void checkFace(int f) {
    if (!faceVerticesDistinct(f) || !faceEdgesHaveLength(f) || !faceHasArea(f)) {
      m_faceUsable[std::size_t(f)] = false;
      return;
    }
    const auto [n, d] = m_p.facePlane(std::size_t(f));
    if (!faceIsPlanar(f, n, d)) {
      m_faceUsable[std::size_t(f)] = false;
      return;
    }
    checkFaceConvex(f, n);
  }

  // At least 3 vertices, none of them used twice.
  bool faceVerticesDistinct(int f) {
    const Face& face = m_p.faces[std::size_t(f)];
    const std::string where = "face " + std::to_string(f);
    const std::size_t k = face.vertices.size();
    std::set<int> distinct(face.vertices.begin(), face.vertices.end());
    if (distinct.size() < 3) {
      report({Check::NonDegenerate, f, -1, -1, -1,
              where + " has " + std::to_string(distinct.size()) +
                  (distinct.size() == 1 ? " distinct vertex" : " distinct vertices") +
                  ": a face needs at least 3"});
      return false;
    }
    if (distinct.size() != k) {
      for (std::size_t i = 0; i < k; ++i) {
        if (std::count(face.vertices.begin(), face.vertices.end(), face.vertices[i]) > 1) {
          report({Check::NonDegenerate, f, face.vertices[i], -1, -1,
                  where + " uses vertex " + std::to_string(face.vertices[i]) + " more than once"});
          break;
        }
      }
      return false;
    }
    return true;
  }

  // Every edge longer than the edge tolerance.
  bool faceEdgesHaveLength(int f) {
    const Face& face = m_p.faces[std::size_t(f)];
    const std::size_t k = face.vertices.size();
    for (std::size_t i = 0; i < k; ++i) {
      const int a = face.vertices[i];
      const int b = face.vertices[(i + 1) % k];
      if (glm::length(m_p.vertices[std::size_t(b)] - m_p.vertices[std::size_t(a)]) <= m_edge) {
        report({Check::NonDegenerate, f, -1, std::min(a, b), std::max(a, b),
                "face " + std::to_string(f) + " has an edge of zero length, " + std::to_string(a) +
                    "-" + std::to_string(b)});
        return false;
      }
    }
    return true;
  }

  // An area above the area tolerance.
  bool faceHasArea(int f) {
    const double area = m_p.faceArea(std::size_t(f));
    if (area > m_area) return true;
    report({Check::NonDegenerate, f, -1, -1, -1,
            "face " + std::to_string(f) + " has no area (" + formatReal(area) +
                ", at most the tolerance " + formatReal(m_area) + ")"});
    return false;
  }

  // Every vertex within the distance tolerance of the face's plane n.x + d = 0; the farthest
  // one is named otherwise.
  bool faceIsPlanar(int f, const Vec3& n, double d) {
    double worst = 0.0;
    int worstVertex = -1;
    for (int i : m_p.faces[std::size_t(f)].vertices) {
      const double dist = std::abs(glm::dot(n, m_p.vertices[std::size_t(i)]) + d);
      if (dist > worst) {
        worst = dist;
        worstVertex = i;
      }
    }
    if (worst <= m_distance) return true;
    report({Check::Planar, f, worstVertex, -1, -1,
            "face " + std::to_string(f) + " is not planar: vertex " + std::to_string(worstVertex) +
                " is " + formatReal(worst) + " from the face's plane (tolerance " +
                formatReal(m_distance) + ")"});
    return false;
  }

  // A convex polygon turns the same way (left, seen from its normal) at every vertex, within
  // the distance tolerance, and winds around once.
  void checkFaceConvex(int f, const Vec3& n) {
    const Face& face = m_p.faces[std::size_t(f)];
    const std::size_t k = face.vertices.size();
    double turning = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      const Vec3& prev = m_p.vertices[std::size_t(face.vertices[(i + k - 1) % k])];
      const Vec3& here = m_p.vertices[std::size_t(face.vertices[i])];
      const Vec3& next = m_p.vertices[std::size_t(face.vertices[(i + 1) % k])];
      const Vec3 e1 = here - prev;
      const Vec3 e2 = next - here;
      const double cross = glm::dot(glm::cross(e1, e2), n);
      // The signed distance of `next` from the line of the edge that arrives at `here`.
      if (cross / glm::length(e1) < -m_distance) {
        report({Check::Convex, f, face.vertices[i], -1, -1,
                "face " + std::to_string(f) +
                    " is not a convex polygon: it turns the other way at vertex " +
                    std::to_string(face.vertices[i])});
        return;
      }
      turning += fpmath::atan2(cross, glm::dot(e1, e2));
    }
    if (turning > 3.0 * std::numbers::pi) {
      report({Check::Convex, f, -1, -1, -1,
              "face " + std::to_string(f) +
                  " is not a convex polygon: its boundary winds around more than once"});
    }
  }

  void checkEdges() {
    for (const Edge& e : m_p.edges()) {
      const std::string name = "edge " + std::to_string(e.a) + "-" + std::to_string(e.b);
      std::vector<int> faces;
      for (const EdgeUse& u : e.uses) faces.push_back(u.face);
      if (e.uses.size() != 2) {
        const std::string used = e.uses.size() == 1 ? "1 face (face " + joinInts(faces) + ")"
                                                    : std::to_string(e.uses.size()) +
                                                          " faces (faces " + joinInts(faces) + ")";
        report({Check::Closed, faces.front(), -1, e.a, e.b,
                name + " is used by " + used + ": the surface is not closed"});
      } else if (e.uses[0].forward == e.uses[1].forward) {
        const int from = e.uses[0].forward ? e.a : e.b;
        const int to = e.uses[0].forward ? e.b : e.a;
        report({Check::Outward, faces[1], -1, e.a, e.b,
                name + " is walked from " + std::to_string(from) + " to " + std::to_string(to) +
                    " by both faces " + std::to_string(faces[0]) + " and " +
                    std::to_string(faces[1]) + ": the faces are not consistently oriented"});
      }
    }
  }

  void checkVolume() {
    const double volume = m_p.volume();
    const double diagonal = m_p.bounds().diagonal();
    const double tiny = m_area * diagonal;
    if (volume < -tiny) {
      report({Check::Outward, -1, -1, -1, -1,
              "the surface encloses negative volume (" + formatReal(volume) +
                  "): its faces are wound clockwise seen from outside"});
    } else if (!(volume > tiny)) {
      report({Check::Outward, -1, -1, -1, -1, "the surface encloses no volume"});
    }
  }

  void checkGlobalConvexity() {
    std::set<int> used;
    for (std::size_t f = 0; f < m_p.faces.size(); ++f) {
      if (!m_faceUsable[f]) {
        // A face that failed an earlier check has no trustworthy plane; the object is not
        // known to be convex.
        m_v.convex = false;
        continue;
      }
      used.insert(m_p.faces[f].vertices.begin(), m_p.faces[f].vertices.end());
    }
    SupportTree tree(m_p.vertices, std::vector<int>(used.begin(), used.end()));
    for (std::size_t f = 0; f < m_p.faces.size(); ++f) {
      if (!m_faceUsable[f]) continue;
      const auto [n, d] = m_p.facePlane(f);
      const int v = tree.farthestAbove(n, -d + m_distance);
      if (v >= 0) {
        const double dist = glm::dot(n, m_p.vertices[std::size_t(v)]) + d;
        report({Check::Convex, int(f), v, -1, -1,
                "vertex " + std::to_string(v) + " is " + formatReal(dist) +
                    " in front of the plane of face " + std::to_string(f) +
                    ": the object is not convex"});
      }
    }
  }

  const Polyhedron& m_p;
  std::string_view m_subject;
  double m_distance = 0.0;
  double m_area = 0.0;
  double m_edge = 0.0;
  std::vector<bool> m_faceUsable;
  std::array<int, CHECK_COUNT> m_counts{};
  Validation m_v;
};

}  // namespace

Validation validateAs(const Polyhedron& p, std::string_view subject,
                      const ValidationTolerances& tol) {
  return Checker(p, subject, tol).run();
}

Validation validate(const Polyhedron& p, std::string_view name, const ValidationTolerances& tol) {
  const std::string subject = "object '" + std::string(name) + "'";
  return validateAs(p, subject, tol);
}

}  // namespace surfsup
