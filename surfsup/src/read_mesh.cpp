// The mesh block: an explicit polyhedral surface, one vertex or face per line.
//
//   object crate mesh
//     vertex 0 0 0 [normal NX NY NZ]
//     face 0 3 2 1
//   end
//
// Vertices are numbered from 0 in the order written; a face lists vertices counter-clockwise
// seen from outside and may only name vertices written before it. Either every vertex has a
// normal (for interpolated shading) or none has.
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "read_object.h"

namespace surfsup {

namespace {

struct VertexLine {
  SourceLocation where;
  bool hasNormal = false;
};

// The mesh read so far: its polyhedron, each vertex's normal (zero when it has none) and line.
struct MeshLines {
  Polyhedron p;
  std::vector<VertexLine> vertexLines;
  std::vector<glm::dvec3> normals;
};

// A "vertex X Y Z [normal X Y Z]" line; false when it has an error (reported).
bool readVertex(StatementArgs& a, MeshLines& m) {
  const auto position = a.vec3("the position of 'vertex'");
  VertexLine vl{a.start(), false};
  glm::dvec3 normal{0.0};
  if (position) {
    const auto readNormal = [&] {
      const auto n = a.vec3("'normal'");
      if (!n) return false;
      const double length = glm::length(*n);
      if (!(length > 0.0) || !std::isfinite(length)) {
        a.error(*a.last(), "a normal must have a finite, nonzero length");
        return false;
      }
      normal = *n / length;
      vl.hasNormal = true;
      return true;
    };
    a.params({{"normal", readNormal, false, ""}}, "'vertex'");
  }
  if (a.failed()) return false;
  m.p.vertices.push_back(*position);
  m.normals.push_back(normal);
  m.vertexLines.push_back(vl);
  return true;
}

// A "face I J K ..." line of vertices written before it; false when it has an error (reported).
bool readFace(StatementArgs& a, MeshLines& m, std::vector<SourceLocation>& faceWhere) {
  Face f;
  while (!a.done()) {
    const auto i = a.integer("a vertex of 'face'");
    if (!i) break;
    if (*i < 0 || *i >= (long long)m.p.vertices.size()) {
      a.error(*a.last(), "vertex " + a.last()->text +
                             " is not defined (vertices are "
                             "numbered from 0; " +
                             std::to_string(m.p.vertices.size()) +
                             " are written before this face)");
      continue;
    }
    f.vertices.push_back(int(*i));
  }
  if (!a.failed() && f.vertices.size() < 3) {
    a.error(a.start(),
            "a face needs at least 3 vertices, found " + std::to_string(f.vertices.size()));
  }
  if (a.failed()) return false;
  m.p.faces.push_back(std::move(f));
  faceWhere.push_back(a.start());
  return true;
}

// Every vertex has a normal or none does; with normals, the faces use them. False (the error
// reported) when they are mixed.
bool applyNormals(MeshLines& m, Diagnostics& d) {
  if (m.vertexLines.empty()) return true;
  const bool first = m.vertexLines.front().hasNormal;
  for (std::size_t i = 1; i < m.vertexLines.size(); ++i) {
    if (m.vertexLines[i].hasNormal != first) {
      d.error(m.vertexLines[i].where, "vertex " + std::to_string(i) +
                                          (first ? " has no normal, but vertex 0 has one"
                                                 : " has a normal, but vertex 0 has none") +
                                          ": give every vertex a normal or none");
      return false;
    }
  }
  if (first) {
    m.p.normals = m.normals;
    for (Face& f : m.p.faces) f.normals = f.vertices;
  }
  return true;
}

// A warning for each vertex no face uses.
void warnUnusedVertices(const MeshLines& m, Diagnostics& d) {
  std::vector<bool> used(m.p.vertices.size(), false);
  for (const Face& f : m.p.faces) {
    for (int i : f.vertices) used[std::size_t(i)] = true;
  }
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i])
      d.warning(m.vertexLines[i].where, "vertex " + std::to_string(i) + " is not used by any face");
  }
}

}  // namespace

std::optional<Polyhedron> readMesh(const std::string& file, const Statement& s, StatementArgs& args,
                                   std::vector<SourceLocation>& faceWhere) {
  args.expectEnd("'mesh' (the vertices and faces follow on their own lines, up to 'end')");
  // Each line's diagnostics go where the object line's go.
  Diagnostics& d = args.diagnostics();
  bool ok = !args.failed();
  if (s.end != nullptr && s.end->tokens.size() > 1) {
    d.error({file, s.end->number, s.end->tokens[1].column},
            "unexpected '" + s.end->tokens[1].text + "' after 'end'");
    ok = false;
  }
  MeshLines m;
  for (const Line* line : s.body) {
    StatementArgs a(file, *line, d);
    const bool lineOk = keyword(*line) == "vertex" ? readVertex(a, m) : readFace(a, m, faceWhere);
    ok = ok && lineOk;
  }
  if (!ok || !applyNormals(m, d)) return std::nullopt;
  // A mesh without faces is refused as a whole; listing its vertices as unused would be noise.
  if (!m.p.faces.empty()) warnUnusedVertices(m, d);
  return std::move(m.p);
}

}  // namespace surfsup
