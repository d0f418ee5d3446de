// tempus: the TEMPUS renderer's command line.
//
//   tempus render SCENE [-o FILE] [--records FILE.exr] [--size WxH] [--box N] [--threads N]
//                       [--no-shadows] [--seed N] [--order ORDER] [--config default|maryland]
//                       [--lut identity|gamma|invert] [--trace FILE] [--unpacker]
//                       [--device local|unix:PATH] [--window [--scale N] [--hold SECONDS] [--inspect]]
//                       [--pace SECONDS|vax[:SCALE]] [--outlines] [--frames DIR] [--gif FILE]
//                       [--view VIEW] [--volumes OBJECT[:LIGHT[:POINT]]]
//                       [--option NAME=VALUE]... [--sampling random|lattice|stratified] [--points N]
//   tempus reproduce [--out DIR] [--no-window] [--scale N] [--pace SECONDS|vax] [--outlines]
//   tempus points SCENE [--seed N] [--option ...] [--sampling ...] [--points N]
//   tempus inspect SCENE X Y [--trace] [--option ...] [--sampling ...] [--points N]
//
// `render` sends every box through the emulated GMR-27 (box writer, device, video output) and
// writes the device's picture; an image wider or taller than 512 bypasses the device.
//
// Each subcommand's --help ends with its exit codes, from the one table (cli/exit_codes.h).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>  // CLI11's one documented header; iwyu names its parts
#include <cli/choices.h>
#include <cli/exit_codes.h>
#include <cmdline/usage_error.h>
#include <cli/numbers.h>
#include <fileio/standard_output.h>
#include <tempus_version/version.h>

#include "commands.h"
#include "teaching_cli.h"

namespace {

// --option, --sampling and --points: the scene as read, changed (tempus::app::SceneEdits).
void addEditOptions(CLI::App& cmd, tempus::app::SceneEdits& edits) {
  cmd.add_option("--option", edits.options,
                 "NAME=VALUE: set a render option as the scene's 'option NAME VALUE' would, e.g. "
                 "fusion=union, volumes=counting (repeatable; docs/surfsup-format.md)");
  cmd.add_option("--sampling", edits.sampling, "Point sets of every distributed light")
      ->transform(cli::choice(surfsup::SAMPLING_NAMES));
  cmd.add_option("--points", edits.points,
                 "The number n of point sources of every distributed light")
      ->transform(cli::decimal<int>());
}

// The device path's options of tempus render (docs/box-writer.md, docs/live.md).
void addDeviceOptions(CLI::App& renderCmd, tempus::app::RenderArgs& render) {
  renderCmd
      .add_option("--config", render.config,
                  "Device configuration: default (Utah, 3 x 8 bits) or maryland (4:4:4, 480 lines)")
      ->transform(cli::choice(tempus::DEVICE_LAYOUT_NAMES));
  renderCmd.add_option("--lut", render.lut, "Colour maps the host loads (default identity)")
      ->transform(cli::choice(tempus::COLOUR_MAP_NAMES));
  renderCmd.add_option("--trace", render.trace,
                       "Record every word and box mark to a trace file (gmr27 replay, disasm)");
  renderCmd.add_flag("--unpacker", render.unpacker,
                     "Send the boxes through the byte unpacker (default configuration only)");
  renderCmd.add_option(
      "--device", render.device,
      "Where the device is: local (in this process) or unix:PATH (a gmr27 serve "
      "socket; readback goes over the link, the file still comes from these words)");
  renderCmd.add_flag(
      "--window", render.window,
      "Show the boxes arriving in a window (keys: H; Space pauses, N steps, Escape stops)");
  renderCmd.add_flag("--paused", render.paused,
                     "With --window: start paused, before the first box");
  renderCmd
      .add_option("--scale", render.scale,
                  "Window pixels per device pixel, 1 to 4 (the window can be resized)")
      ->check(CLI::Range(1, 4));
  renderCmd
      .add_option("--hold", render.hold,
                  "After the render, keep the window SECONDS (default: until Escape or closed)")
      ->check(cli::finite(0.0, 3600.0));
}

CLI::App* addRenderCommand(CLI::App& app, tempus::app::RenderArgs& render) {
  CLI::App* renderCmd = app.add_subcommand(
      "render",
      "Render a scene through the emulated GMR-27 and write its video output to an image file "
      "(an image larger than 512x512 bypasses the device)");
  renderCmd->add_option("scene", render.scene, "The .surf scene file")->required();
  renderCmd->add_option(
      "-o,--output", render.output,
      "The image file (the format follows the extension); without it <scene>.png, "
      "or with --window nothing");
  renderCmd->add_option("--records", render.records,
                        "Also write the frame's cell records as a multichannel OpenEXR file");
  renderCmd->add_option("--size", render.size, "Image size WxH, overriding the scene's");
  renderCmd
      ->add_option("--box", render.box, "Buffer box size N (N x N boxes), overriding the scene's")
      ->transform(cli::decimal<int>());
  renderCmd->add_option("--threads", render.threads, "Threads computing boxes (0: one per core)")
      ->transform(cli::decimal<int>())
      ->check(CLI::Range(0, 256));
  renderCmd->add_flag("--no-shadows", render.noShadows, "Render without shadows");
  renderCmd
      ->add_option("--seed", render.seed, "Replace every distributed light's seed (0 to 2^64-1)")
      ->transform(cli::decimal<std::uint64_t>());
  renderCmd->add_option("--order", render.order, "Box order (default rows)")
      ->transform(cli::choice(tempus::BOX_ORDER_NAMES));
  renderCmd->add_flag("--quiet", render.quiet, "No progress and no final line");
  addDeviceOptions(*renderCmd, render);
  addEditOptions(*renderCmd, render.edits);
  tempus::app::addTeachingOptions(*renderCmd, render);
  renderCmd->footer(cli::footerFor("tempus render"));
  return renderCmd;
}

CLI::App* addPointsCommand(CLI::App& app, tempus::app::PointsArgs& points) {
  CLI::App* pointsCmd = app.add_subcommand("points", "Print every light's point-source set");
  pointsCmd->add_option("scene", points.scene, "The .surf scene file")->required();
  pointsCmd
      ->add_option("--seed", points.seed, "Replace every distributed light's seed (0 to 2^64-1)")
      ->transform(cli::decimal<std::uint64_t>());
  addEditOptions(*pointsCmd, points.edits);
  const std::string format =
      "Output, per light in scene order: a line \"light L 'NAME' (KIND): n = N\", KIND point, at "
      "infinity or distributed; then for a light at infinity one line \"  direction DX DY DZ\" "
      "(the unit direction its rays travel), otherwise one line \"  K X Y Z\" per point source "
      "K = 0 .. n-1 (world coordinates, %.17g, enough digits to read back the same doubles).";
  pointsCmd->footer(format + "\n\n" + cli::footerFor("tempus points"));
  return pointsCmd;
}

CLI::App* addInspectCommand(CLI::App& app, tempus::app::InspectArgs& inspect) {
  CLI::App* inspectCmd =
      app.add_subcommand("inspect", "Print the cell record at pixel (X, Y), Y from the top");
  inspectCmd->add_option("scene", inspect.scene, "The .surf scene file")->required();
  inspectCmd->add_option("x", inspect.x, "Pixel column")
      ->required()
      ->transform(cli::decimal<int>());
  inspectCmd->add_option("y", inspect.y, "Pixel row, from the top")
      ->required()
      ->transform(cli::decimal<int>());
  inspectCmd->add_flag("--trace", inspect.trace,
                       "Print every step of the shadow algorithm for the cell");
  inspectCmd->add_option("--size", inspect.size, "Image size WxH, overriding the scene's");
  inspectCmd->add_flag("--no-shadows", inspect.noShadows, "Inspect without shadows");
  inspectCmd
      ->add_option("--seed", inspect.seed, "Replace every distributed light's seed (0 to 2^64-1)")
      ->transform(cli::decimal<std::uint64_t>());
  addEditOptions(*inspectCmd, inspect.edits);
  inspectCmd->footer(cli::footerFor("tempus inspect"));
  return inspectCmd;
}

}  // namespace

int main(int argc, char** argv) {
  fileio::checkStandardOutputAtExit("tempus: error: ");
  CLI::App app{
      "tempus: the TEMPUS renderer of Shapiro and Badler (1984), with umbra and penumbra "
      "shadows from distributed light sources.\n"
      "Each subcommand's --help lists its exit codes."};
  app.set_version_flag("--version", tempus_version::line("tempus"));
  app.require_subcommand(1);
  tempus::app::RenderArgs render;
  CLI::App* renderCmd = addRenderCommand(app, render);
  tempus::app::ReproduceArgs reproduce;
  CLI::App* reproduceCmd = tempus::app::addReproduceCommand(app, reproduce);
  reproduceCmd->footer(cli::footerFor("tempus reproduce"));
  tempus::app::PointsArgs points;
  CLI::App* pointsCmd = addPointsCommand(app, points);
  tempus::app::InspectArgs inspect;
  CLI::App* inspectCmd = addInspectCommand(app, inspect);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cmdline::handleParseError(app, e, "tempus", 2);
  }
  if (*renderCmd) return tempus::app::runRender(render);
  if (*reproduceCmd) return tempus::app::runReproduce(reproduce);
  if (*pointsCmd) return tempus::app::runPoints(points);
  if (*inspectCmd) return tempus::app::runInspect(inspect);
  return 2;
}
