#include "tempus/inspect.h"

#include <cstdio>

#include "tempus/encode8.h"
#include "tempus/renderer.h"

namespace tempus {

namespace {

std::string fmt3(const Vec3& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
  return buf;
}

const char* kindName(int kind) {
  switch (kind) {
    case FACE_FAR_CAP: return "far cap";
    case FACE_NEAR_PLANE: return "near-plane cap";
    case FACE_SIDE: return "silhouette side";
    case FACE_NEAR_CAP: return "near cap (lit face)";
  }
  return "?";
}

}  // namespace

BufferBox renderCell(const Scene& scene, const FrameGeometry& geometry, int x, int y,
                     ShadowTrace* trace) {
  BufferBox box;
  box.exactRecords = true;  // the records exactly as the paper's steps leave them
  renderBox(scene, geometry, PixelRect{x, y, x + 1, y + 1}, box, trace);
  return box;
}

void printCellRecord(std::ostream& out, const Scene& scene, const BufferBox& box, int x, int y) {
  const std::size_t i = box.index(x, y);
  out << "cell (" << x << ", " << y << ")\n";
  if (box.object[i] < 0) {
    out << "  z: infinite (nothing was tiled here: the background)\n";
  } else {
    const SceneObject& o = scene.objects[std::size_t(box.object[i])];
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", 1.0 / box.w[i]);
    out << "  z: " << buf << " (view depth along the view axis)\n";
    out << "  object: " << box.object[i] << " '" << o.name << "', face " << box.face[i] << "\n";
    out << "  normal: " << fmt3(box.N[i]) << "\n";
    out << "  point P: " << fmt3(box.P[i]) << "\n";
  }
  out << "  Sf list:";
  bool any = false;
  for (int l = 0; l < box.lights; ++l) {
    const std::size_t r = box.record(l, i);
    if (!(box.flags[r] & SF_EXISTS)) continue;
    any = true;
    const SceneLight& light = scene.lights[std::size_t(l)];
    out << "\n    light " << l << " '" << light.name << "': point source level "
        << (box.sfLevel(l, i) ? 1 : 0) << ", object level " << box.objectLevel[r]
        << ", darkness level " << box.darkness[r] << " of n = " << light.n();
  }
  out << (any ? "\n" : " NIL\n");
  if (!box.unionSets.empty()) {
    // Under the union fusion: the exact set of blocked point sources per light.
    for (int l = 0; l < box.lights; ++l) {
      const int words = box.unionSets.words(l);
      out << "  blocked point sources of light " << l << ": {";
      bool first = true;
      for (int k = 0; k < 32 * words; ++k) {
        if (!box.blocked(l, i, k)) continue;
        out << (first ? "" : ", ") << k;
        first = false;
      }
      out << "}\n";
    }
  }
  out << "  Sb list:";
  any = false;
  for (int l = 0; l < box.lights; ++l) {
    const std::size_t r = box.record(l, i);
    if (!(box.flags[r] & SB_EXISTS)) continue;
    any = true;
    out << "\n    light " << l << " '" << scene.lights[std::size_t(l)].name
        << "': point source level " << (box.sbLevel(l, i) ? 1 : 0);
  }
  out << (any ? "\n" : " NIL\n");
  out << "  (point source and object levels are those left by the last point source and the last"
         " object processed)\n";
  const Vec3& I = box.intensity[i];
  out << "  intensity: " << fmt3(I) << " -> codes " << int(encode8(I.r)) << " " << int(encode8(I.g))
      << " " << int(encode8(I.b)) << "\n";
}

void PrintingTrace::beginObject(int caster) {
  m_out << "object " << caster << " '" << m_scene.objects[std::size_t(caster)].name
        << "': reset object levels\n";
}

void PrintingTrace::shadowFace(int light, int point, const VolumeFace& face, bool setSf,
                               bool setSb) {
  m_out << "  light " << light << " point " << point << ": " << (face.front ? "front" : "back")
        << " face (" << kindName(face.kind) << ") sets " << (setSf ? "Sf" : "")
        << (setSf && setSb ? " and " : "") << (setSb ? "Sb" : "") << "\n";
}

void PrintingTrace::pointSourceDone(int light, int point, bool blocked) {
  if (!blocked) return;
  m_out << "  light " << light << " point " << point
        << ": both point source levels 1, the cell is in its shadow: object level + 1\n";
}

void PrintingTrace::objectDone(int caster, const std::vector<std::uint32_t>& objectLevel,
                               const std::vector<std::uint32_t>& darkness) {
  m_out << "  after object " << caster << ":";
  for (std::size_t l = 0; l < darkness.size(); ++l) {
    m_out << (l ? "," : "") << " light " << l << " object level " << objectLevel[l]
          << ", darkness level " << darkness[l];
  }
  m_out << "\n";
}

}  // namespace tempus
