#include "teaching_cli.h"

#include <array>

#include <cli/choices.h>
#include <cli/numbers.h>
#include <tempus/teaching/teaching_views.h>

namespace tempus::app {

void addTeachingOptions(CLI::App& render, RenderArgs& args) {
  TeachingArgs& t = args.teaching;
  render.add_option(
      "--pace", t.pace,
      "Wait before each box reaches the device: SECONDS per box, or vax (the time a "
      "VAX-11/780 took, from the cost model of docs/vax-pace.md; vax:SCALE scales it)");
  render.add_flag("--outlines", t.outlines,
                  "Draw each box's outline and number on the overlay plane after the box (EGW "
                  "vectors, WAC characters)");
  render.add_option("--frames", t.frames,
                    "Write the device's picture after every box to DIR/frame-NNNN.png (and "
                    "DIR/frames.txt naming each frame's box)");
  render.add_option("--gif", t.gif, "Write the boxes' arrival as an animated GIF");
  render.add_option(
      "--view", t.view,
      "A false-colour view as indices and a palette: " + viewForms() + " (docs/teaching.md)");
  render.add_flag("--legend", t.legend,
                  "With --view: draw the legend (swatches and labels) into the written files too; "
                  "the window shows it and stdout lists it either way");
  render.add_option("--volumes", t.volumes,
                    "Draw the shadow volumes of OBJECT[:LIGHT[:POINT]] as a wireframe on the "
                    "overlay (default: every light, every point source)");
  render.add_flag(
      "--inspect", args.inspect,
      "With --window: after the render, click a pixel and press Return (the device's ENTER): "
      "its cell record, as tempus inspect prints it");
}

CLI::App* addReproduceCommand(CLI::App& app, ReproduceArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "Render every figure of the paper (scenes/fig*.surf, then scenes/workstation.surf) through "
      "the GMR-27 into DIR, with a labelled contact sheet; in a window when a display is present");
  cmd->add_option("--out", args.out, "The folder for the figures and contact-sheet.png")
      ->capture_default_str();
  cmd->add_option("--scenes", args.scenes,
                  "The folder holding fig*.surf (default: scenes, else the scenes installed with "
                  "tempus, in share/tempus/scenes beside its bin/)");
  cmd->add_flag("--no-window", args.noWindow, "Never open a window, even with a display");
  cmd->add_option("--pace", args.pace,
                  "Seconds per box, or vax / vax:SCALE (docs/vax-pace.md); default 0");
  cmd->add_flag("--outlines", args.outlines,
                "Box outlines and numbers on the overlay (also in the files)");
  cmd->add_option("--order", args.order, "Box order (default rows)")
      ->transform(cli::choice(BOX_ORDER_NAMES));
  cmd->add_option("--threads", args.threads, "Threads computing boxes (0: one per core)")
      ->transform(cli::decimal<int>())
      ->check(CLI::Range(0, 256));
  cmd->add_flag("--paused", args.paused,
                "Start paused in the window, before the first box (Space resumes, N steps)");
  cmd->add_flag("--quiet", args.quiet, "No progress and no final line");
  cmd->add_option("--scale", args.scale,
                  "Window pixels per device pixel, 1 to 4 (the window can be resized)")
      ->transform(cli::decimal<int>())
      ->check(CLI::Range(1, 4));
  cmd->add_option("--hold", args.hold, "Seconds each finished figure stays in the window")
      ->capture_default_str()
      ->check(cli::finite(0.0, 3600.0));
  return cmd;
}

}  // namespace tempus::app
