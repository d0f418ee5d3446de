#pragma once
// The SurfsUp symbol table: named object definitions, the instances that place them in the world,
// the materials, lights, camera, image and render options of a scene. TEMPUS is built from it.
//
// Sources: the paper, "A Modified Depth-Buffer" ("The objects are stored in a symbol table where
// they can be retrieved and used for input to the shaded graphics part of the TEMPUS system") and
// "Light Source Model".
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "surfsup/colour.h"
#include "surfsup/material.h"
#include "surfsup/polyhedron.h"
#include "surfsup/source_location.h"
#include "surfsup/transform.h"
#include "surfsup/validation.h"

namespace surfsup {

// A named object definition, in its own coordinates.
struct ObjectDef {
  std::string name;
  std::string source;  // how it was made: "box 2 2 1", "mesh", "obj \"chair.obj\""
  Polyhedron local;
  Validation validation;  // of the definition in its own coordinates
  SourceLocation where;
};

// An object placed in the world with a transform and a material. Validation runs on `world`.
struct Instance {
  std::string name;
  std::string object;  // the ObjectDef it references
  std::vector<TransformStep> transform;
  glm::dmat4 matrix{1.0};
  Polyhedron world;
  Validation validation;
  Material material;
  bool castsShadows = true;  // default: true for closed objects, false for open surfaces
  bool castsGiven = false;   // whether "casts" was written (an open surface asked to cast)
  bool drawn = true;
  SourceLocation where;
};

enum class LightKind { Point, Infinite, Distributed };
enum class Sampling { Random, Lattice, Stratified };
// The samplings' names, by enumerator.
inline constexpr std::array<std::string_view, 3> SAMPLING_NAMES{"random", "lattice", "stratified"};

struct Light {
  std::string name;
  LightKind kind = LightKind::Point;
  Colour intensity;                // I, as written
  Vec3 position{0.0};              // Point
  Vec3 direction{0.0, 0.0, -1.0};  // Infinite: the direction its rays travel
  // Distributed: a SurfsUp shape placed in the world.
  std::string shapeObject;
  std::vector<TransformStep> transform;
  Polyhedron shape;  // in world space
  Validation shapeValidation;
  int points = 1;  // n, the size of the point-source set
  Sampling sampling = Sampling::Random;
  std::uint64_t seed = 1;
  bool drawn = false;         // a light's shape is not drawn unless asked
  bool castsShadows = false;  // nor does it cast shadows
  SourceLocation where;
};

struct Camera {
  bool given = false;
  Vec3 eye{0.0, -10.0, 5.0};
  Vec3 lookAt{0.0};
  Vec3 up{0.0, 0.0, 1.0};
  double fovDegrees = 40.0;  // the vertical full angle
  double nearPlane = 0.0;    // 0: chosen from the scene's size
  SourceLocation where;
};

struct OptionValue {
  std::string name;
  std::string value;  // as written, validated against optionSpecs()
  SourceLocation where;
};

class SymbolTable {
 public:
  std::map<std::string, ObjectDef> objects;
  std::map<std::string, Material> materials;
  std::vector<Instance> instances;  // in the order written
  std::vector<Light> lights;        // in the order written; numbered from 0
  Camera camera;
  int width = 512;
  int height = 512;
  SourceLocation imageWhere;
  int boxSize = 64;
  SourceLocation boxWhere;
  Colour ambient = Colour::fromRgb({0.2, 0.2, 0.2});  // Ia
  SourceLocation ambientWhere;
  std::vector<OptionValue> options;  // in the order written, each name at most once
  std::vector<std::string> files;    // every file read, the main file first

  const ObjectDef* findObject(const std::string& name) const;
  const Instance* findInstance(const std::string& name) const;
  const Light* findLight(const std::string& name) const;
  const OptionValue* findOption(const std::string& name) const;
  // The option's written value, or its default from optionSpecs(). Asking for a name that is
  // not in optionSpecs() is a programming error and throws std::invalid_argument.
  std::string option(const std::string& name) const;
  bool optionBool(const std::string& name) const;  // "on" / "off"
  double optionReal(const std::string& name) const;
  long long optionInteger(const std::string& name) const;
  // The value of the choice option `name` as an enumerator of E, whose enumerators 0, 1, ... are
  // the words `names`. The caller owns E and its names; they must be exactly the option's
  // choices in optionSpecs(), in its order (the first the default), or it throws
  // std::invalid_argument, a programming error: a misspelt, missing or extra name fails the first
  // scene read.
  template <class E, std::size_t N>
  E choice(const std::string& name, const std::array<std::string_view, N>& names) const {
    return E(choiceIndex(name, names));
  }
  // The position of the option's value among `names`, checked as choice() says.
  std::size_t choiceIndex(const std::string& name, std::span<const std::string_view> names) const;
};

// Whether two tables describe the same scene: every field compared exactly except the source
// locations. When they differ and `why` is given, it names the first difference found.
bool equivalent(const SymbolTable& a, const SymbolTable& b, std::string* why = nullptr);

}  // namespace surfsup
