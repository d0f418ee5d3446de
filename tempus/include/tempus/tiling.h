#pragma once
// Tiling: scan conversion of every polygon into the box's modified depth buffer.
//
// Sources: the paper, "A Modified Depth-Buffer": "Intensity values are not computed and stored
// during the tiling process, which is why the object pointer and normal fields are necessary";
// "The normal is that of the polygon at this point: possibly an interpolated value that is
// computed during the tiling process."
//
// Each cell keeps the nearest inverse depth, the object and the face; a fragment replaces the cell
// only when strictly nearer, so of two coplanar polygons the first in scene order stays. After
// tiling, resolveCells computes each covered cell's world point P at the pixel centre and its
// normal: the face's, or the face's vertex normals interpolated at P by mean value coordinates
// (barycentric on triangles), which is perspective-correct because it is done in world space.
#include <vector>

#include "tempus/buffer_box.h"
#include "tempus/frame_geometry.h"
#include "tempus/scene.h"

namespace tempus {

// Tiles the polygons into the box. With `inFrontOf`, a fragment must also be strictly nearer than
// that buffer's cell (the opaque depths a transparent object is tiled against).
void tilePolygons(BufferBox& box, const std::vector<TilePolygon>& polygons,
                  const BufferBox* inFrontOf = nullptr);

// P and N for every cell of the box, 0 where no object is. The normal of an open (two-sided)
// surface is turned toward the eye.
void resolveCells(BufferBox& box, const Scene& scene);

// A face without a normal at every vertex is shaded with its plane's normal.
inline bool flatFace(const surfsup::Face& f) {
  return f.normals.size() != f.vertices.size() || f.vertices.size() < 3;
}

// The normal of `face` at point p: interpolated when the face has vertex normals.
Vec3 surfaceNormal(const SceneObject& object, int face, const Vec3& p);

}  // namespace tempus
