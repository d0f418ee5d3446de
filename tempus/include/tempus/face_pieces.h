#pragma once
// A face as convex pieces for the rasterizer: the face itself when it is convex, otherwise the
// triangles of an ear-clipping of it in its own plane. Pieces keep the face's vertex indices, so
// edges they share are rasterized gap-free.
#include <cstddef>
#include <vector>

#include <surfsup/polyhedron.h>

namespace tempus {

std::vector<std::vector<int>> convexPieces(const surfsup::Polyhedron& mesh, std::size_t face,
                                           const glm::dvec3& normal);

}  // namespace tempus
