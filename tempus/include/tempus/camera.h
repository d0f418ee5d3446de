#pragma once
// The perspective camera and the screen conventions every tempus stage shares (docs/renderer.md,
// Conventions: Camera, Image, Depth).
//
// Pixel (X, Y) counts X from the left and Y from the top; every sample is taken at the pixel
// centre (X + 0.5, Y + 0.5) in global pixel coordinates. View space has the eye at the origin,
// +x to the right, +y up and +z along the view axis; the records' Z is that view-space z. Depth
// tests compare the screen-linear inverse depth w = 1/z, which over a planar polygon is an affine
// function of the screen position and is always evaluated from the polygon's plane equation.
#include <optional>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace tempus {

using Vec3 = glm::dvec3;

// w(sx, sy) = a sx + (b sy + c): the inverse view depth over one plane. The grouping is fixed so a
// rasterizer can hoist a row's b sy + c and still produce the same bits as at().
struct DepthPlane {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  double row(double sy) const { return b * sy + c; }
  double at(double sx, double sy) const { return a * sx + row(sy); }
};

class Camera {
 public:
  // Builds the camera, or returns nothing with `error` set for a degenerate one (the eye at the
  // look-at point, up along the view, a field of view outside (0, 180), a near plane <= 0).
  static std::optional<Camera> make(const Vec3& eye, const Vec3& lookAt, const Vec3& up,
                                    double fovDegrees, double nearPlane, int width, int height,
                                    std::string& error);

  const Vec3& eye() const { return m_eye; }
  const Vec3& forward() const { return m_forward; }
  const Vec3& right() const { return m_right; }
  const Vec3& up() const { return m_up; }
  double nearPlane() const { return m_near; }
  double focal() const { return m_focal; }  // pixels per unit of x/z
  int width() const { return m_width; }
  int height() const { return m_height; }

  // World to view space.
  Vec3 toView(const Vec3& p) const;
  // View space (z > 0) to screen: (cx + F x / z, cy - F y / z).
  glm::dvec2 toScreen(const Vec3& view) const;
  // The world direction through screen point (sx, sy), scaled so its view z component is 1.
  Vec3 rayDirection(double sx, double sy) const;
  // Its two parts, rayDirection(sx, sy) == rayColumn(sx) + rayRow(sy) to the bit, so a loop over
  // a box can compute each once per column and once per row.
  Vec3 rayColumn(double sx) const;
  Vec3 rayRow(double sy) const;
  // The world point on the ray through (sx, sy) at inverse depth w.
  Vec3 worldPoint(double sx, double sy, double w) const { return m_eye + rayDirection(sx, sy) / w; }
  // The inverse-depth plane of the world plane n . x + d = 0; nothing when the plane passes
  // through the eye (it is seen edge-on and covers no pixel centre).
  std::optional<DepthPlane> depthPlane(const Vec3& n, double d) const;

 private:
  Vec3 m_eye{0.0}, m_forward{0.0}, m_right{0.0}, m_up{0.0};
  double m_near = 0.0;
  double m_focal = 1.0;
  double m_cx = 0.0, m_cy = 0.0;
  int m_width = 0, m_height = 0;
};

}  // namespace tempus
