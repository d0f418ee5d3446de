#include "cursor_inspect.h"

#include <array>
#include <ostream>
#include <span>

#include <grinnell/protocol/encode.h>
#include <grinnell/protocol/mode_bits.h>
#include <tempus/inspect.h>

namespace tempus::app {

namespace enc = grinnell::protocol::encode;
namespace spd = grinnell::protocol::spd;
using grinnell::protocol::Word;

std::optional<CursorPick> readCursorPick(grinnell::protocol::WordSink& words,
                                         const grinnell::device::Device& device, int width,
                                         int height) {
  // FIDELITY: the host looks at the interrupt flag first instead of blocking in the read.
  if (!device.interruptPending()) return std::nullopt;
  std::array<Word, 2> answer{};
  // The interrupt word: `000004` after ENTER (gmr27-sources.md, "Interrupt reads").
  const Word waitWords[] = {enc::SPD(spd::INTRP), enc::RPD()};
  words.write(waitWords);
  words.read(std::span<Word>(answer.data(), 1));
  // Cursor 1's element and line (LPA 2 x cursor + coordinate), then the card deselected.
  const Word cursorWords[] = {enc::SPD(spd::CURSOR), enc::LPA(2), enc::RPD()};
  words.write(cursorWords);
  words.read(answer);
  words.write(enc::SPD(0));
  const int element = int(answer[0] & 0777u), line = int(answer[1] & 0777u);
  CursorPick pick;
  pick.x = element;
  pick.y = height - 1 - line;  // device line 0 is the image's bottom row
  pick.inside = element < width && line < height;
  return pick;
}

void printPick(std::ostream& out, const CursorPick& pick, const Scene& scene,
               const FrameGeometry& geometry, bool trace) {
  if (!pick.inside) {
    out << "cursor at device element " << pick.x << ", line " << scene.height - 1 - pick.y
        << ": outside the " << scene.width << "x" << scene.height << " image\n"
        << std::flush;
    return;
  }
  PrintingTrace steps(out, scene);
  steps.x = pick.x;
  steps.y = pick.y;
  const BufferBox box = renderCell(scene, geometry, pick.x, pick.y, trace ? &steps : nullptr);
  printCellRecord(out, scene, box, pick.x, pick.y);
  out << std::flush;
}

}  // namespace tempus::app
