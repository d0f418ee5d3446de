#pragma once
// The scene TEMPUS renders, built once from a SurfsUp symbol table: the camera, the image and box
// sizes, the ambient intensity, the constant c, the objects in world space with their materials,
// and the lights with their point-source sets.
//
// Sources: the paper, "A Modified Depth-Buffer", "Light Source Model", "Shadow Computation By
// Superposition"; docs/architecture.md, "One render, end to end" steps 1 and 2.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <surfsup/diagnostics.h>
#include <surfsup/limits.h>
#include <surfsup/symbol_table.h>

#include "tempus/camera.h"

namespace tempus {

struct SceneMaterial {
  Vec3 colour{1.0};  // C, linear RGB
  double ka = 0.2;
  double kd = 0.8;
  double specular = 0.0;  // W
  double glossiness = 10.0;
  double transmittance = 0.0;
};

// A face plane: normal . x + d = 0, the normal unit and outward.
struct Plane {
  Vec3 normal{0.0};
  double d = 0.0;
  double distance(const Vec3& p) const {
    return normal.x * p.x + normal.y * p.y + normal.z * p.z + d;
  }
};

// A closed convex piece of a caster, when the caster is made of several (an open surface closed by
// pasting back faces: one part per face).
struct CasterPart {
  surfsup::Polyhedron mesh;
  std::vector<Plane> planes;
};

struct SceneObject {
  std::string name;
  surfsup::SourceLocation where;
  surfsup::Polyhedron mesh;   // world space
  std::vector<Plane> planes;  // one per face
  SceneMaterial material;
  bool closed = true;
  bool convex = true;
  bool casts = true;        // processed as a caster by the shadow algorithm
  bool castsGiven = false;  // the instance said `casts on` or `casts off`
  bool drawn = true;        // tiled into the depth buffer
  bool transparent = false;
  int lightIndex = -1;            // >= 0 for a light's drawn or casting shape
  Vec3 emission{0.0};             // a drawn light shape shows its intensity
  std::vector<CasterPart> parts;  // empty: the mesh itself is the caster
  bool twoSided() const { return !closed; }
};

// The choice options of a scene, each enumeration beside the words of its option in the option
// table's order (the first its default): buildScene reads them with SymbolTable::choice, which
// checks the words against the table, so a word misspelt here fails the first scene read.
enum class Fusion { Max, Union };
inline constexpr std::array<std::string_view, 2> FUSION_NAMES{"max", "union"};
enum class VolumeMode { Paper, Counting };
inline constexpr std::array<std::string_view, 2> VOLUME_NAMES{"paper", "counting"};
enum class OpenCasters { Refuse, Paste };
inline constexpr std::array<std::string_view, 2> OPEN_CASTERS_NAMES{"refuse", "paste"};
enum class LightShading { Centroid, Points };
inline constexpr std::array<std::string_view, 2> LIGHT_SHADING_NAMES{"centroid", "points"};
enum class TransparentShadows { Opaque, Attenuate };
inline constexpr std::array<std::string_view, 2> TRANSPARENT_SHADOWS_NAMES{"opaque", "attenuate"};
enum class Terminator { Faces, Smooth };
inline constexpr std::array<std::string_view, 2> TERMINATOR_NAMES{"faces", "smooth"};

struct SceneLight {
  std::string name;
  surfsup::SourceLocation where;
  surfsup::LightKind kind = surfsup::LightKind::Point;
  Vec3 intensity{1.0};       // I, linear RGB
  Vec3 position{0.0};        // point: the source; distributed: the shape's area-weighted centroid
  Vec3 direction{0.0};       // infinite: the unit direction the rays travel
  std::vector<Vec3> points;  // the point-source set; one point for a point source
  int n() const { return int(points.size()); }
  bool atInfinity() const { return kind == surfsup::LightKind::Infinite; }
};

// What the command line may override.
struct SceneOverrides {
  std::optional<int> width, height;
  std::optional<int> boxSize;
  std::optional<bool> shadows;
  std::optional<std::uint64_t> seed;  // replaces every distributed light's seed
};

// Limits, each reported as an error naming the statement: the reader's own (surfsup/limits.h),
// so that what `surfsup check` passes renders.
inline constexpr int MAX_RENDER_SIDE = surfsup::MAX_IMAGE_SIDE;
inline constexpr int MAX_BOX_SIDE = surfsup::MAX_BOX_SIDE;
inline constexpr int MAX_POINTS_PER_LIGHT = surfsup::MAX_POINTS_PER_LIGHT;

struct Scene {
  Camera camera;
  int width = 512;
  int height = 512;
  int boxSize = 64;
  Vec3 ambient{0.2};  // Ia
  double c = 1.0;
  bool shadows = true;
  Fusion fusion = Fusion::Max;
  VolumeMode volumes = VolumeMode::Paper;
  bool shadePerPoint = false;         // light-shading points (needs fusion union)
  bool attenuateTransparent = false;  // transparent-shadows attenuate (needs fusion union)
  bool smoothTerminator = false;      // terminator smooth (not with volumes counting)
  std::vector<SceneObject> objects;
  std::vector<SceneLight> lights;
  surfsup::Bounds bounds;  // every object and light shape
  std::vector<std::string> files;

  int boxesAcross() const { return (width + boxSize - 1) / boxSize; }
  int boxesDown() const { return (height + boxSize - 1) / boxSize; }
  int boxCount() const { return boxesAcross() * boxesDown(); }
};

// Builds the scene; on any error reports it (file:line:col of the statement) and returns nothing.
std::optional<Scene> buildScene(const surfsup::SymbolTable& table, const SceneOverrides& overrides,
                                surfsup::Diagnostics& diagnostics);

}  // namespace tempus
