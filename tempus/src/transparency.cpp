#include "tempus/transparency.h"

#include "tempus/shading.h"
#include "tempus/shadows.h"
#include "tempus/tiling.h"

namespace tempus {

void compositeTransparent(BufferBox& box, const Scene& scene, const FrameGeometry& geometry) {
  BufferBox temporary;
  for (std::size_t k = 0; k < geometry.transparentOrder.size(); ++k) {
    const int objectIndex = geometry.transparentOrder[k];
    if (geometry.objectBounds[std::size_t(objectIndex)].intersect(box.rect).empty()) continue;
    temporary.allocate(box.rect, box.lights);
    tilePolygons(temporary, geometry.transparent[k], &box);
    resolveCells(temporary, scene);
    shadowBox(temporary, scene, geometry);
    shadeBox(temporary, scene);
    // FIDELITY: "The computed intensity values are then used to attenuate the preliminary
    // intensity values": read as a blend by the transmittance t, t I_behind + (1 - t) I_object.
    const double t = scene.objects[std::size_t(objectIndex)].material.transmittance;
    for (std::size_t i = 0; i < box.cells(); ++i) {
      if (temporary.object[i] < 0) continue;
      box.intensity[i] = t * box.intensity[i] + (1.0 - t) * temporary.intensity[i];
    }
  }
}

}  // namespace tempus
