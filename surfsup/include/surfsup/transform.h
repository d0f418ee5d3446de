#pragma once
// Instance transforms, applied in the order written: "translate 1 0 0 rotate z 90" first moves
// the object, then rotates the moved object about the world origin.
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "surfsup/source_location.h"

namespace surfsup {

struct TransformStep {
  enum class Kind { Translate, Rotate, Scale };
  Kind kind = Kind::Translate;
  glm::dvec3 v{0.0};  // translate: offset; scale: factors; rotate: unused
  char axis = 'z';    // rotate: 'x', 'y' or 'z'
  double degrees = 0.0;
  SourceLocation where;
};

// The matrix of the steps applied in order: M = S_k ... S_2 S_1.
glm::dmat4 composeTransform(const std::vector<TransformStep>& steps);

}  // namespace surfsup
