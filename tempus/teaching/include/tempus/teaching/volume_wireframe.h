#pragma once
// A shadow volume as a wireframe on the screen: every edge of the world-space solid once, clipped
// to the camera's near plane, projected with the scene's camera, clipped to the image and given in
// device coordinates for box_overlay.h's vectors.
//
// Models: Crow's shadow volume as the paper draws it in its Figure 1, seen from the eye.
// Sources: the paper, Figure 1 ("Shadow Volume") and "Shadow Computation By Superposition" ("a
// different shadow volume is generated from each silhouette"); docs/renderer.md, "Screen
// conventions" (Camera, Image, Device).
// Not emulated: nothing of 1984 (FIDELITY: a teaching view).
#include <optional>
#include <string>
#include <vector>

#include "tempus/teaching/box_overlay.h"
#include "tempus/camera.h"
#include "tempus/convex_solid.h"
#include "tempus/frame_geometry.h"
#include "tempus/scene.h"

namespace tempus {

// The solid's edges on a width x height image: each edge shared by two faces once, in the order
// the faces first walk them; an edge wholly behind the near plane or off the image is dropped.
std::vector<DeviceSegment> solidWireframe(const ConvexSolid& solid, const Camera& camera, int width,
                                          int height);

// A small cross (arms of `arm` pixels) at a world point, when it lies in front of the near plane
// and on the image: the point source a volume belongs to.
std::vector<DeviceSegment> pointMarker(const Vec3& world, const Camera& camera, int width,
                                       int height, int arm = 3);

// Clips the screen segment a-b (pixel coordinates, Y from the top) to the image rectangle
// [0, width] x [0, height]; false when nothing is left. Liang-Barsky.
bool clipToImage(glm::dvec2& a, glm::dvec2& b, int width, int height);

// The device point of a screen point inside the image: element floor(x), line H - 1 - floor(y).
DeviceSegment toDevice(const glm::dvec2& a, const glm::dvec2& b, int width, int height);

// "OBJECT[:LIGHT[:POINT]]" (tempus render --volumes) split at its colons into `parts`; false with
// `error` when it has more than three parts or an empty one. Checked before the scene is read.
bool parseVolumesSpec(const std::string& text, std::vector<std::string>& parts, std::string& error);

// The wireframe tempus render --volumes draws for `parts` (parseVolumesSpec): the shadow volumes
// of the object for point source POINT of LIGHT (without POINT every point source of the light,
// without LIGHT every light), each volume's edges (solidWireframe) followed by a cross at its
// point source when that is not at infinity (pointMarker). `geometry` is prepared with
// FrameOptions::keepSolids. Nothing with `error` ("--volumes: ...") for a name or number the scene
// does not have, an object that casts no shadow, or counted volumes. Empty when no edge is in view.
std::optional<std::vector<DeviceSegment>> volumesWireframe(const Scene& scene,
                                                           const FrameGeometry& geometry,
                                                           const std::vector<std::string>& parts,
                                                           std::string& error);

}  // namespace tempus
