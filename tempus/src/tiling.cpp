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

// FIDELITY: "possibly an interpolated value that is computed during the tiling process": the
// normal is interpolated after tiling, once per visible cell, at its world point P (mean value
// coordinates of the face's vertex normals), not for every fragment the tiler writes.
void resolveCells(BufferBox& box, const Scene& scene) {
  using namespace lanes;
  const Camera& camera = scene.camera;
  // The ray's column part once per column of the box (camera.worldPoint's own arithmetic), its
  // channels side by side for four columns at a time.
  const std::size_t width = std::size_t(box.width());
  std::vector<double> columns(3 * width);
  double* cx = columns.data();
  double* cy = cx + width;
  double* cz = cy + width;
  for (std::size_t k = 0; k < width; ++k) {
    const Vec3 c = camera.rayColumn(box.rect.x0 + double(k) + 0.5);
    cx[k] = c.x, cy[k] = c.y, cz[k] = c.z;
  }
  const Vec3 eye = camera.eye();
  const F64x4 ex = splat(eye.x), ey = splat(eye.y), ez = splat(eye.z);
  const F64x4 zero = splat(0.0);
  for (int y = box.rect.y0; y < box.rect.y1; ++y) {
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
      const int f = faces[k];
      if (o >= 0 && objects[k + 1] == o && objects[k + 2] == o && objects[k + 3] == o &&
          faces[k + 1] == f && faces[k + 2] == f && faces[k + 3] == f) {
        // Four cells of one face: its flat normal is looked up once, and on a two-sided object
        // each lane turns it by resolveCell's test, glm::dot's order (x + y) + z.
        const SceneObject& so = scene.objects[std::size_t(o)];
        if (flatFace(so.mesh.faces[std::size_t(f)])) {
          const Vec3 n = so.planes[std::size_t(f)].normal;
          F64x4 nx = splat(n.x), ny = splat(n.y), nz = splat(n.z);
          if (so.twoSided()) {
            const I64x4 away =
                (I64x4)(((nx * (ex - px) + ny * (ey - py)) + nz * (ez - pz)) < zero);
            nx = select(away, -nx, nx), ny = select(away, -ny, ny), nz = select(away, -nz, nz);
          }
          storeFour(P + k, px, py, pz);
          storeFour(N + k, nx, ny, nz);
          continue;
        }
      }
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
}

}  // namespace tempus
