#include "tempus/camera.h"

#include <cmath>

#include <fpmath/fpmath.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace tempus {

std::optional<Camera> Camera::make(const Vec3& eye, const Vec3& lookAt, const Vec3& up,
                                   double fovDegrees, double nearPlane, int width, int height,
                                   std::string& error) {
  const Vec3 view = lookAt - eye;
  const double viewLength = glm::length(view);
  if (!(viewLength > 0.0)) {
    error = "the eye is at the look-at point: the view direction is undefined";
    return std::nullopt;
  }
  const Vec3 f = view / viewLength;
  const Vec3 side = glm::cross(f, up);
  const double sideLength = glm::length(side);
  if (!(sideLength > 1e-12 * glm::length(up)) || !(glm::length(up) > 0.0)) {
    error = "the up vector is zero or along the view direction";
    return std::nullopt;
  }
  if (!(fovDegrees > 0.0 && fovDegrees < 180.0)) {
    error = "the field of view must be between 0 and 180 degrees";
    return std::nullopt;
  }
  if (!(nearPlane > 0.0)) {
    error = "the near plane must be in front of the eye (near > 0)";
    return std::nullopt;
  }
  Camera c;
  c.m_eye = eye;
  c.m_forward = f;
  c.m_right = side / sideLength;
  c.m_up = glm::cross(c.m_right, f);
  c.m_near = nearPlane;
  c.m_width = width;
  c.m_height = height;
  c.m_cx = 0.5 * width;
  c.m_cy = 0.5 * height;
  // Square pixels; fov is the vertical full angle.
  c.m_focal = 0.5 * height / fpmath::tan(glm::radians(0.5 * fovDegrees));
  return c;
}

Vec3 Camera::toView(const Vec3& p) const {
  const Vec3 d = p - m_eye;
  return {glm::dot(d, m_right), glm::dot(d, m_up), glm::dot(d, m_forward)};
}

glm::dvec2 Camera::toScreen(const Vec3& v) const {
  return {m_cx + m_focal * v.x / v.z, m_cy - m_focal * v.y / v.z};
}

Vec3 Camera::rayColumn(double sx) const {
  const double a = (sx - m_cx) / m_focal;
  return m_forward + a * m_right;
}

Vec3 Camera::rayRow(double sy) const {
  const double b = (m_cy - sy) / m_focal;
  return b * m_up;
}

Vec3 Camera::rayDirection(double sx, double sy) const { return rayColumn(sx) + rayRow(sy); }

std::optional<DepthPlane> Camera::depthPlane(const Vec3& n, double d) const {
  // In view space the plane is nv . p + dv = 0. A point on the ray through (sx, sy) is
  // p = z (a, b, 1) with a = (sx - cx) / F and b = (cy - sy) / F, so
  // w = 1 / z = -(nv.x a + nv.y b + nv.z) / dv, affine in (sx, sy).
  const Vec3 nv{glm::dot(n, m_right), glm::dot(n, m_up), glm::dot(n, m_forward)};
  const double dv = glm::dot(n, m_eye) + d;
  if (dv == 0.0) return std::nullopt;
  DepthPlane p;
  p.a = -nv.x / (m_focal * dv);
  p.b = nv.y / (m_focal * dv);
  p.c = (nv.x * m_cx / m_focal - nv.y * m_cy / m_focal - nv.z) / dv;
  return p;
}

}  // namespace tempus
