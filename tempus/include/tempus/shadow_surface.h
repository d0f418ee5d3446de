#pragma once
// Shadow volumes for any closed mesh, counted (the `volumes counting` option, beyond 1984).
//
// Models: the counting of shadow-volume faces that Crow (1977) describes and later work made
// robust: the volume of (object O, point source p) is bounded by O's lit faces (the near cap), one
// quad per silhouette edge extruded away from p to infinity, and O's dark faces projected to
// infinity (the far cap). The surface is closed for any closed O, convex or not; the number of its
// faces behind a cell, back faces counting +1 and front faces -1, is the number of times the cell
// is inside it ("z-fail" counting), so a cell is in shadow from p exactly when that count is above
// zero. Counting behind the cell needs nothing between the eye and the cell, so it holds with the
// eye inside a volume and with volumes crossing the near plane.
// Sources: the paper, "Conclusions" (its method "depends upon the objects being convex, closed
// surfaces"); docs/conformance.md, "Beyond 1984: options".
//
// Faces are kept in homogeneous coordinates (the extruded vertices have w = 0), clipped against the
// near plane and a guard band around the image, and projected. A face at infinity has inverse
// depth 0, behind every cell. Where a face lies on the cell's own surface (the near cap on a lit
// face of O), the rule is: a front face on the cell counts as behind it, a back face on it does
// not. That makes a cell on a face count as outside the volume, as the paper's test does.
//
// FIDELITY: beyond the paper, which needs convex casters (it suggests splitting them).
#include "tempus/frame_geometry.h"
#include "tempus/scene.h"
#include "tempus/shadow_volume.h"

namespace tempus {

// The counted volume of (object, source) on the screen; faces carry their facing from their screen
// winding. `lit` classifies the object's faces.
VolumeOnScreen buildCountedVolume(const SceneObject& object, const PointSource& source,
                                  const Camera& camera);

}  // namespace tempus
