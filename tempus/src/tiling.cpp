#include "tempus/tiling.h"

#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/geometric.hpp>

#include "tempus/lanes.h"

namespace tempus {

void tilePolygons(BufferBox& box, const std::vector<TilePolygon>& polygons,
                  const BufferBox* inFrontOf) {
  const std::size_t width = std::size_t(box.width());
  for (const TilePolygon& tp : polygons) {
    const DepthPlane& plane = tp.poly.depth;
    rasterizeSpans(tp.poly, box.rect, [&](int y, int xs, int xe) {
      const double rowDepth = plane.row(y + 0.5);
      const std::size_t row = std::size_t(y - box.rect.y0) * width;
      for (int x = xs; x <= xe; ++x) {
        const std::size_t i = row + std::size_t(x - box.rect.x0);
        const double w = plane.a * (x + 0.5) + rowDepth;    // from the polygon's plane
        if (inFrontOf && !(w > inFrontOf->w[i])) continue;  // hidden by the opaque scene
        if (w > box.w[i]) {                                 // the depth test
          box.w[i] = w;
          box.object[i] = tp.object;
          box.face[i] = tp.face;
        }
      }
    });
  }
}

Vec3 surfaceNormal(const SceneObject& object, int face, const Vec3& p) {
  const surfsup::Face& f = object.mesh.faces[std::size_t(face)];
  const Vec3 faceN = object.planes[std::size_t(face)].normal;
  if (flatFace(f)) return faceN;
  // Mean value coordinates of p in the face's polygon (Floater 2003): weight_i =
  // (tan(a_{i-1}/2) + tan(a_i/2)) / |v_i - p|, a_i the angle at p from v_i to v_{i+1}.
  const std::size_t k = f.vertices.size();
  std::vector<Vec3> d(k);
  std::vector<double> len(k);
  for (std::size_t i = 0; i < k; ++i) {
    d[i] = object.mesh.vertices[std::size_t(f.vertices[i])] - p;
    len[i] = glm::length(d[i]);
    if (len[i] <= 1e-12) return glm::normalize(object.mesh.normals[std::size_t(f.normals[i])]);
  }
  std::vector<double> tanHalf(k);
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = (i + 1) % k;
    const double sinA = glm::dot(glm::cross(d[i], d[j]), faceN);
    const double cosA = glm::dot(d[i], d[j]);
    const double denom = len[i] * len[j] + cosA;
    if (std::abs(sinA) <= 1e-12 * len[i] * len[j] && cosA < 0.0) {
      // p lies on the edge i -> j: interpolate linearly along it.
      const double t = len[i] / (len[i] + len[j]);
      const Vec3 n = (1.0 - t) * object.mesh.normals[std::size_t(f.normals[i])] +
                     t * object.mesh.normals[std::size_t(f.normals[j])];
      return glm::length(n) > 0.0 ? glm::normalize(n) : faceN;
    }
    tanHalf[i] = sinA / denom;
  }
  Vec3 n(0.0);
  double total = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const double wgt = (tanHalf[(i + k - 1) % k] + tanHalf[i]) / len[i];
    n += wgt * object.mesh.normals[std::size_t(f.normals[i])];
    total += wgt;
  }
  if (!(std::abs(total) > 0.0) || !(glm::length(n) > 0.0)) return faceN;
  return glm::normalize(n / total);
}

namespace {

// The cell's normal from its world point P: its face's, or interpolated, and turned to the eye on
// a two-sided object.
inline void resolveCell(BufferBox& box, const Scene& scene, const Vec3& eye, std::size_t i,
                        const Vec3& P) {
  const SceneObject& o = scene.objects[std::size_t(box.object[i])];
  const std::size_t f = std::size_t(box.face[i]);
  // surfaceNormal's own first case, taken here without the call for the common flat face.
  Vec3 N = flatFace(o.mesh.faces[f]) ? o.planes[f].normal : surfaceNormal(o, box.face[i], P);
  if (o.twoSided() && glm::dot(o.planes[f].normal, eye - P) < 0.0) {
    N = -N;
  }
  box.P[i] = P;
  box.N[i] = N;
}

// Four cells' channels, lane k to cell k.
inline void storeFour(Vec3* out, const lanes::F64x4& x, const lanes::F64x4& y,
                      const lanes::F64x4& z) {
  for (int lane = 0; lane < lanes::WIDTH; ++lane) out[lane] = Vec3(x[lane], y[lane], z[lane]);
}

}  // namespace

namespace {

// The columns' parts of the cells' rays (camera.worldPoint's own arithmetic), channel by channel,
// and the eye, splat for four cells at a time.
struct ColumnRays {
  std::vector<double> x, y, z;
  Vec3 eye;
  lanes::F64x4 ex, ey, ez;
};

// Four cells of one flat face: its normal looked up once, and on a two-sided object each lane
// turned by resolveCell's test, glm::dot's order (x + y) + z. False when the four cells are not
// of one flat face, for resolveCell to take one by one.
bool resolveFlatFour(const Scene& scene, const int* objects, const int* faces,
                     const ColumnRays& rays, lanes::F64x4 px, lanes::F64x4 py, lanes::F64x4 pz,
                     Vec3* P, Vec3* N) {
  using namespace lanes;
  const int o = objects[0], f = faces[0];
  if (o < 0 || objects[1] != o || objects[2] != o || objects[3] != o || faces[1] != f ||
      faces[2] != f || faces[3] != f)
    return false;
  const SceneObject& so = scene.objects[std::size_t(o)];
  if (!flatFace(so.mesh.faces[std::size_t(f)])) return false;
  const Vec3 n = so.planes[std::size_t(f)].normal;
  F64x4 nx = splat(n.x), ny = splat(n.y), nz = splat(n.z);
  if (so.twoSided()) {
    const F64x4 toEye = (nx * (rays.ex - px) + ny * (rays.ey - py)) + nz * (rays.ez - pz);
    const I64x4 away = (I64x4)(toEye < splat(0.0));
    nx = select(away, -nx, nx), ny = select(away, -ny, ny), nz = select(away, -nz, nz);
  }
  storeFour(P, px, py, pz);
  storeFour(N, nx, ny, nz);
  return true;
}

// Row y of the box: every cell's P and N.
void resolveRow(BufferBox& box, const Scene& scene, const ColumnRays& rays, int y) {
  using namespace lanes;
  const Camera& camera = scene.camera;
  const std::size_t width = std::size_t(box.width());
  const double* cx = rays.x.data();
  const double* cy = rays.y.data();
  const double* cz = rays.z.data();
  const Vec3& eye = rays.eye;
  const F64x4 ex = rays.ex, ey = rays.ey, ez = rays.ez;
  const F64x4 zero = splat(0.0);
  const Vec3 rowPart = camera.rayRow(y + 0.5);
  const std::size_t row = box.index(box.rect.x0, y);
  const int* objects = box.object.data() + row;
  const int* faces = box.face.data() + row;
  const double* w = box.w.data() + row;
  Vec3* P = box.P.data() + row;
  Vec3* N = box.N.data() + row;
  std::size_t k = 0;
  // P = eye + (column + row) / w, four cells at once: the same operations in the same order
  // on each lane as on one cell below (tempus/lanes.h), so the same bits. An uncovered cell's
  // P and N are 0, as the records show them.
  for (; k + WIDTH <= width; k += WIDTH) {
    const int o = objects[k];
    if ((o & objects[k + 1] & objects[k + 2] & objects[k + 3]) < 0) {
      storeFour(P + k, zero, zero, zero);  // all uncovered
      storeFour(N + k, zero, zero, zero);
      continue;
    }
    const F64x4 wv{w[k], w[k + 1], w[k + 2], w[k + 3]};
    const F64x4 px = ex + (F64x4{cx[k], cx[k + 1], cx[k + 2], cx[k + 3]} + splat(rowPart.x)) / wv;
    const F64x4 py = ey + (F64x4{cy[k], cy[k + 1], cy[k + 2], cy[k + 3]} + splat(rowPart.y)) / wv;
    const F64x4 pz = ez + (F64x4{cz[k], cz[k + 1], cz[k + 2], cz[k + 3]} + splat(rowPart.z)) / wv;
    if (resolveFlatFour(scene, objects + k, faces + k, rays, px, py, pz, P + k, N + k)) continue;
    for (int lane = 0; lane < WIDTH; ++lane) {
      const std::size_t c = k + std::size_t(lane);
      if (objects[c] < 0) {
        P[c] = Vec3(0.0), N[c] = Vec3(0.0);
        continue;
      }
      resolveCell(box, scene, eye, row + c, Vec3(px[lane], py[lane], pz[lane]));
    }
  }
  for (; k < width; ++k) {
    if (objects[k] < 0) {
      P[k] = Vec3(0.0), N[k] = Vec3(0.0);
      continue;
    }
    const Vec3 p = eye + (Vec3(cx[k], cy[k], cz[k]) + rowPart) / w[k];
    resolveCell(box, scene, eye, row + k, p);
  }
}

}  // namespace

// FIDELITY: "possibly an interpolated value that is computed during the tiling process": the
// normal is interpolated after tiling, once per visible cell, at its world point P (mean value
// coordinates of the face's vertex normals), not for every fragment the tiler writes.
void resolveCells(BufferBox& box, const Scene& scene) {
  // The ray's column part once per column of the box, its channels side by side for four columns
  // at a time.
  const std::size_t width = std::size_t(box.width());
  ColumnRays rays{std::vector<double>(width),
                  std::vector<double>(width),
                  std::vector<double>(width),
                  scene.camera.eye(),
                  {},
                  {},
                  {}};
  for (std::size_t k = 0; k < width; ++k) {
    const Vec3 c = scene.camera.rayColumn(box.rect.x0 + double(k) + 0.5);
    rays.x[k] = c.x, rays.y[k] = c.y, rays.z[k] = c.z;
  }
  rays.ex = lanes::splat(rays.eye.x), rays.ey = lanes::splat(rays.eye.y),
  rays.ez = lanes::splat(rays.eye.z);
  for (int y = box.rect.y0; y < box.rect.y1; ++y) resolveRow(box, scene, rays, y);
}

}  // namespace tempus
