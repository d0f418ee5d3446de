#pragma once
// Shading: the paper's intensity formula, per RGB channel.
//
// Sources: the paper, "Shadow Computation By Superposition" (I_att = (I/n)(n - dl)) and the
// formula after the pseudo-code,
//   I = Ia ka + Sum (I_att / (c + d)) (kd (L . N) + W(theta) (R . E)^n),
// with this project's reading (docs/renderer.md, "Shading"): the object colour C multiplies the
// ambient and diffuse terms, max(0, .) clamps both dot products, the specular term is 0 where
// L . N <= 0, W is a constant per material, the glossiness exponent is called `glossiness` here
// (the paper's n, a name kept for the point-set size), d is the distance to a point source or to a
// distributed source's area-weighted centroid, and d = 0 for a source at infinity.
#include <cstddef>
#include <vector>

#include "tempus/buffer_box.h"
#include "tempus/scene.h"

namespace tempus {

// I_att = (I / n)(n - dl) for one channel set, from I / n (the intensity of one point source,
// computed once per light).
inline Vec3 attenuatedIntensity(const Vec3& perPoint, int n, double dl) {
  return perPoint * (double(n) - dl);
}

// How much of one light reaches a cell: the number of its point sources that illuminate it
// (n - dl, or the sum of their transmissions through transparent casters), and, where kept, each
// point source's transmission.
struct LightReach {
  double litPoints = 0.0;
  const float* perPoint = nullptr;  // n values, or null
};

// What reaches cell i of the box from every light.
void cellReach(const BufferBox& box, const Scene& scene, std::size_t cell,
               std::vector<LightReach>& out);

// The intensity of cell i of the box by the formula, one cell at a time (black where uncovered).
Vec3 shadeCell(const BufferBox& box, const Scene& scene, std::size_t cell);

// Shades every covered cell of the box into box.intensity; uncovered cells are black. The same
// bits as shadeCell at every cell: where a light's reach is n - dl (no transmissions kept) and an
// object has no specular term and is not a light's shape, four neighbouring cells are shaded at
// once (tempus/lanes.h), each lane by the same operations in the same order.
void shadeBox(BufferBox& box, const Scene& scene);

}  // namespace tempus
