#include "surfsup/transform.h"

#include <fpmath/fpmath.h>
#include <glm/gtc/matrix_transform.hpp>

namespace surfsup {

namespace {

// glm::rotate(glm::dmat4(1.0), radians, axis), expression for expression, with fpmath's cosine and
// sine in place of the C library's, so a rotation has the same bits in the programs and the page.
glm::dmat4 rotation(double radians, const glm::dvec3& axis) {
  const double c = fpmath::cos(radians);
  const double s = fpmath::sin(radians);
  const glm::dvec3 temp((1.0 - c) * axis);
  glm::dmat4 r;
  r[0][0] = c + temp[0] * axis[0];
  r[0][1] = temp[0] * axis[1] + s * axis[2];
  r[0][2] = temp[0] * axis[2] - s * axis[1];
  r[1][0] = temp[1] * axis[0] - s * axis[2];
  r[1][1] = c + temp[1] * axis[1];
  r[1][2] = temp[1] * axis[2] + s * axis[0];
  r[2][0] = temp[2] * axis[0] + s * axis[1];
  r[2][1] = temp[2] * axis[1] - s * axis[0];
  r[2][2] = c + temp[2] * axis[2];
  const glm::dmat4 m(1.0);
  glm::dmat4 out;
  out[0] = m[0] * r[0][0] + m[1] * r[0][1] + m[2] * r[0][2];
  out[1] = m[0] * r[1][0] + m[1] * r[1][1] + m[2] * r[1][2];
  out[2] = m[0] * r[2][0] + m[1] * r[2][1] + m[2] * r[2][2];
  out[3] = m[3];
  return out;
}

}  // namespace

glm::dmat4 composeTransform(const std::vector<TransformStep>& steps) {
  glm::dmat4 m(1.0);
  for (const TransformStep& s : steps) {
    glm::dmat4 step(1.0);
    switch (s.kind) {
      case TransformStep::Kind::Translate: step = glm::translate(glm::dmat4(1.0), s.v); break;
      case TransformStep::Kind::Scale: step = glm::scale(glm::dmat4(1.0), s.v); break;
      case TransformStep::Kind::Rotate: {
        const glm::dvec3 axis = s.axis == 'x'   ? glm::dvec3(1, 0, 0)
                                : s.axis == 'y' ? glm::dvec3(0, 1, 0)
                                                : glm::dvec3(0, 0, 1);
        step = rotation(glm::radians(s.degrees), axis);  // a unit axis: glm's normalize is exact
        break;
      }
    }
    // Each step acts on the result of the ones before it.
    m = step * m;
  }
  return m;
}

}  // namespace surfsup
