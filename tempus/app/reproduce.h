#pragma once
// tempus reproduce: every figure of the paper made again (docs/teaching.md, docs/figures.md).
//
// Renders scenes/fig*.surf in name order, then scenes/workstation.surf when it is there, each
// through the emulated GMR-27 into DIR/<name>.png, then a labelled contact sheet of all of them
// composed on the device (DIR/contact-sheet.png), and prints what it wrote. When a display is
// present it also shows each figure arriving box by box in one window (--no-window: never).
#include <string>

#include <tempus/renderer.h>

namespace tempus::app {

struct ReproduceArgs {
  std::string out = "out/figures";
  std::string scenes;  // empty: ./scenes, else the scenes installed with tempus (installed_data.h)
  bool noWindow = false;
  std::string pace;       // as tempus render --pace (the window's pace; 0 s per box by default)
  bool outlines = false;  // box outlines and numbers on the overlay, in the window and the files
  BoxOrder order = BoxOrder::RowMajor;
  int threads = 0;
  int scale = 1;        // window pixels per device pixel, 1 to 4
  double hold = 1.0;    // seconds each finished figure stays in the window
  bool paused = false;  // start paused in the window (Space resumes, N steps)
  bool quiet = false;   // no progress and no final line
};

int runReproduce(const ReproduceArgs& args);

}  // namespace tempus::app
