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

}  // namespace

std::optional<Polyhedron> readMesh(const std::string& file, const Statement& s,
                                   StatementArgs& args, std::vector<SourceLocation>& faceWhere) {
  args.expectEnd("'mesh' (the vertices and faces follow on their own lines, up to 'end')");
  // Each line's diagnostics go where the object line's go.
  Diagnostics& d = args.diagnostics();
  bool ok = !args.failed();
  if (s.end != nullptr && s.end->tokens.size() > 1) {
    d.error({file, s.end->number, s.end->tokens[1].column},
            "unexpected '" + s.end->tokens[1].text + "' after 'end'");
    ok = false;
  }
  Polyhedron p;
  std::vector<VertexLine> vertexLines;
  std::vector<glm::dvec3> normals;
  for (const Line* line : s.body) {
    StatementArgs a(file, *line, d);
    if (keyword(*line) == "vertex") {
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
      if (a.failed()) {
        ok = false;
        continue;
      }
      p.vertices.push_back(*position);
      normals.push_back(normal);
      vertexLines.push_back(vl);
    } else {
      Face f;
      while (!a.done()) {
        const auto i = a.integer("a vertex of 'face'");
        if (!i) break;
        if (*i < 0 || *i >= (long long)p.vertices.size()) {
          a.error(*a.last(), "vertex " + a.last()->text + " is not defined (vertices are "
                             "numbered from 0; " + std::to_string(p.vertices.size()) +
                             " are written before this face)");
          continue;
        }
        f.vertices.push_back(int(*i));
      }
      if (!a.failed() && f.vertices.size() < 3) {
        a.error(a.start(), "a face needs at least 3 vertices, found " +
                               std::to_string(f.vertices.size()));
      }
      if (a.failed()) {
        ok = false;
        continue;
      }
      p.faces.push_back(std::move(f));
      faceWhere.push_back(a.start());
    }
  }
  if (!ok) return std::nullopt;
  if (!vertexLines.empty()) {
    const bool first = vertexLines.front().hasNormal;
    for (std::size_t i = 1; i < vertexLines.size(); ++i) {
      if (vertexLines[i].hasNormal != first) {
        d.error(vertexLines[i].where,
                "vertex " + std::to_string(i) + (first ? " has no normal, but vertex 0 has one"
                                                       : " has a normal, but vertex 0 has none") +
                    ": give every vertex a normal or none");
        return std::nullopt;
      }
    }
    if (first) {
      p.normals = normals;
      for (Face& f : p.faces) f.normals = f.vertices;
    }
  }
  // A mesh without faces is refused as a whole; listing its vertices as unused would be noise.
  if (p.faces.empty()) return p;
  std::vector<bool> used(p.vertices.size(), false);
  for (const Face& f : p.faces) {
    for (int i : f.vertices) used[std::size_t(i)] = true;
  }
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i]) d.warning(vertexLines[i].where, "vertex " + std::to_string(i) + " is not used by any face");
  }
  return p;
}

}  // namespace surfsup
