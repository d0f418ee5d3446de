#pragma once
// The checks SurfsUp makes on every object and on every instance in world space, and what each
// found. TEMPUS reads the flags to accept or refuse an instance as a caster for each shadow mode:
// the paper's shadow volumes need convex closed casters ("Conclusions"). The tolerances are
// documented in docs/surfsup-format.md ("Validation").
#include <string>
#include <string_view>
#include <vector>

#include "surfsup/polyhedron.h"

namespace surfsup {

enum class Check { Finite, NonDegenerate, Planar, Closed, Outward, Convex };

// The check's name as printed: "finite", "non-degenerate", "planar", "closed", "outward",
// "convex".
const char* checkName(Check check);

// One problem a check found, with the face, vertex or edge it concerns (-1 where none), so the
// reader can point at the line that wrote it.
struct ValidationIssue {
  Check check = Check::Finite;
  int face = -1;
  int vertex = -1;
  int edgeA = -1;  // an edge, edgeA < edgeB
  int edgeB = -1;
  std::string message;
};

struct Validation {
  bool finite = true;         // no NaN or infinite coordinate or normal
  bool nonDegenerate = true;  // every face has >= 3 distinct vertices and area above tolerance
  bool planar = true;         // every vertex of a face within the planarity tolerance of its plane
  // Every edge used by exactly two faces. Whether the two walk it in opposite directions is
  // the `outward` check, so that a closed mesh with inconsistent orientation can be told apart
  // from an open one (loading refuses the first and accepts the second).
  bool closed = true;
  bool outward = true;  // closed, every edge walked once each way, positive volume
  bool convex = true;   // every face a convex polygon, every vertex on or behind every
                        // face's plane (within tolerance)
  // One line per problem found, each naming the object and the face or edge, e.g.
  // "object 'crate': edge 3-7 is used by 1 face (face 2): the surface is not closed". At most
  // MAX_ISSUES_PER_CHECK lines per check, then one line saying how many more there are.
  std::vector<std::string> messages;
  std::vector<ValidationIssue> issues;  // the same problems, structured; messages[i] = issues[i]

  // Whether any shadow mode can render it: finite, non-degenerate, planar, and, if closed,
  // consistently outward.
  bool renderable() const { return finite && nonDegenerate && planar && (!closed || outward); }
  // The paper's casters: closed, outward and convex.
  bool paperCaster() const { return renderable() && closed && outward && convex; }
  bool passed(Check check) const;
};

inline constexpr int MAX_ISSUES_PER_CHECK = 8;

struct ValidationTolerances {
  // Planarity and convexity distances are relative to the bounding-box diagonal of the object.
  double relativeDistance = 1e-6;
  // A face is degenerate when its area is below this fraction of the squared diagonal.
  double relativeArea = 1e-14;
  // An edge shorter than this fraction of the diagonal has zero length: its face is degenerate.
  double relativeEdge = 1e-9;
};

// Runs every check. `name` is used in the messages ("object 'name': ...").
Validation validate(const Polyhedron& p, std::string_view name,
                    const ValidationTolerances& tol = {});
// As validate(), with the whole subject of the messages given ("instance 'lamp1'").
Validation validateAs(const Polyhedron& p, std::string_view subject,
                      const ValidationTolerances& tol = {});

}  // namespace surfsup
