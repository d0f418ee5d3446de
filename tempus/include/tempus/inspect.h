#pragma once
// The cell inspector: one cell of the modified depth buffer printed as the paper's prose defines
// its record ("A Modified Depth-Buffer"; the paper's Figure 2 is not in its text): z, the object
// pointer (object and face), the normal, the Sf list (per light: point source level, object level,
// darkness level) and the Sb list (per light: point source level).
#include <cstdint>
#include <ostream>
#include <vector>

#include "tempus/buffer_box.h"
#include "tempus/frame_geometry.h"
#include "tempus/scene.h"
#include "tempus/shadows.h"

namespace tempus {

// Renders the one cell (X, Y): every value is a function of the global pixel position only, so a
// 1x1 box gives the cell exactly as the whole frame does.
BufferBox renderCell(const Scene& scene, const FrameGeometry& geometry, int x, int y,
                     ShadowTrace* trace = nullptr);

void printCellRecord(std::ostream& out, const Scene& scene, const BufferBox& box, int x, int y);

// A ShadowTrace that prints every step for its cell.
class PrintingTrace : public ShadowTrace {
 public:
  PrintingTrace(std::ostream& out, const Scene& scene) : m_out(out), m_scene(scene) {}
  void beginObject(int caster) override;
  void shadowFace(int light, int point, const VolumeFace& face, bool setSf, bool setSb) override;
  void pointSourceDone(int light, int point, bool blocked) override;
  void objectDone(int caster, const std::vector<std::uint32_t>& objectLevel,
                  const std::vector<std::uint32_t>& darkness) override;

 private:
  std::ostream& m_out;
  const Scene& m_scene;
};

}  // namespace tempus
