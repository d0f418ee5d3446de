// The paper's work per box and per frame, counted (see box_stats.h).
//
// Models: the loops of the paper's pseudo-code over one buffer box.
// Sources: the paper, "A Modified Depth-Buffer", "Mathematical Model Of The Penumbra Effect".
// Not emulated: the machine's time; vax_model.h turns these counts into seconds.
#include "tempus/teaching/box_stats.h"

#include <cstddef>
#include <vector>

namespace tempus {

std::uint64_t coveredCentres(const ScreenPolygon& poly, const PixelRect& clip) {
  const PixelRect r = poly.bounds.intersect(clip);
  if (r.empty()) return 0;
  std::uint64_t n = 0;
  for (int y = r.y0; y < r.y1; ++y) {
    int xs, xe;
    // rowSpan gives exactly the pixels rasterize() visits on the row.
    if (rowSpan(poly, r, y, xs, xe)) n += std::uint64_t(xe - xs + 1);
  }
  return n;
}

BoxStats countBoxOperations(const Scene& scene, const FrameGeometry& geometry,
                            const BufferBox& box) {
  BoxStats s;
  const PixelRect& rect = box.rect;
  s.cells = box.cells();
  for (const TilePolygon& tp : geometry.opaque) {
    const std::uint64_t n = coveredCentres(tp.poly, rect);
    if (n == 0) continue;
    ++s.polygons;
    s.tiledFragments += n;
  }
  for (std::size_t i = 0; i < box.cells(); ++i) {
    if (box.object[i] >= 0) ++s.visibleCells;
  }
  // Transparent objects: each is tiled into a temporary buffer against the opaque depths and its
  // cells are shaded again (transparency.cpp).
  for (const auto& polys : geometry.transparent) {
    for (const TilePolygon& tp : polys) {
      const std::uint64_t n = coveredCentres(tp.poly, rect);
      if (n == 0) continue;
      ++s.polygons;
      s.tiledFragments += n;
      rasterize(tp.poly, rect, [&](int x, int y, double w) {
        if (w > box.w[box.index(x, y)]) ++s.transparentCells;
      });
    }
  }
  if (scene.shadows) {
    s.casters = geometry.casters.size();
    s.pointSources = geometry.volumes.size();
    for (const VolumeOnScreen& vol : geometry.volumes) {
      if (vol.bounds.intersect(rect).empty()) continue;
      bool reaches = false;
      for (const VolumeFace& f : vol.faces) {
        const std::uint64_t n = coveredCentres(f.poly, rect);
        if (n == 0) continue;
        reaches = true;
        ++s.shadowFaces;
        s.shadowFragments += n;
      }
      if (reaches) ++s.volumes;
    }
    for (std::size_t r = 0; r < box.flags.size(); ++r) {
      if (box.flags[r] & SF_EXISTS) ++s.sfRecords;
      if (box.flags[r] & SB_EXISTS) ++s.sbRecords;
    }
  }
  for (std::size_t i = 0; i < box.cells(); ++i) {
    if (box.object[i] < 0) continue;
    const SceneObject& o = scene.objects[std::size_t(box.object[i])];
    if (o.lightIndex >= 0) continue;  // a drawn light shape shows its intensity, unshaded
    for (const SceneLight& l : scene.lights) {
      ++s.lightTerms;
      if (!l.atInfinity()) ++s.distanceTerms;
      if (o.material.specular > 0.0) ++s.specularTerms;
    }
  }
  return s;
}

FrameStats countFrameOperations(const Scene& scene, const FrameGeometry& geometry) {
  FrameStats f;
  for (const SceneObject& o : scene.objects) {
    if (o.drawn) f.vertices += o.mesh.vertices.size();
  }
  f.polygons = geometry.opaque.size();
  for (const auto& polys : geometry.transparent) f.polygons += polys.size();
  if (!scene.shadows) return f;
  std::uint64_t points = 0;
  for (const SceneLight& l : scene.lights) points += std::uint64_t(l.n());
  for (int c : geometry.casters)
    f.faceTests += scene.objects[std::size_t(c)].planes.size() * points;
  f.volumes = geometry.volumes.size();
  for (const VolumeOnScreen& vol : geometry.volumes) {
    f.volumeFaces += vol.faces.size();
    for (const VolumeFace& face : vol.faces) f.volumeEdges += face.poly.edges.size();
  }
  return f;
}

}  // namespace tempus
