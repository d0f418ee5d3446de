#pragma once
// The point-source set of a distributed light source.
//
// Sources: the paper, "Shadow Computation By Superposition": the set is made once when the light
// is created ("necessary when generating frames for animation"), points lie on the light's
// polyhedral surface, "the number of point sources in a face is proportional to the relative area
// of the face", and points are generated "randomly or by superimposing a lattice".
//
// The rules where the paper is silent (docs/point-sets.md):
// - Face counts: n times the face's share of the total area, rounded by largest remainder
//   (Hamilton's method); equal remainders go to the lower face index.
// - Random: one SplitMix64 stream per light, seeded by the light's seed, consumed face by face.
//   Each point picks a triangle of the face's fan by area (one draw), then a point uniform in it
//   (two draws: s = sqrt(r1), P = (1 - s) A + s (1 - r2) B + s r2 C).
// - Lattice: m points on a face are the centres of an r x c grid over the face's bounding
//   rectangle in its own frame (u along the face's first edge), r c = m, with c / r closest to the
//   rectangle's aspect. For a face that is not its bounding rectangle, the grid is refined at that
//   aspect until at least m cell centres fall inside the face, and the m nearest its centroid are
//   kept.
// - Stratified (beyond 1984): the lattice's grid with one uniform random point in each cell.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <surfsup/polyhedron.h>
#include <surfsup/symbol_table.h>

namespace tempus {

// How many of n points each face gets (largest remainder).
std::vector<int> faceCounts(const surfsup::Polyhedron& shape, int n);

// The whole set, in face order. Returns nothing with `error` set when the shape cannot carry one
// (no area, a non-convex face).
std::optional<std::vector<glm::dvec3>> makePointSet(const surfsup::Polyhedron& shape, int n,
                                                    surfsup::Sampling sampling, std::uint64_t seed,
                                                    std::string& error);

// The grid shape (rows, columns) for m points on a rectangle of the given aspect (width/height).
std::pair<int, int> latticeGrid(int m, double aspect);

}  // namespace tempus
