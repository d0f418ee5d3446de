#pragma once
// The tempus program's subcommands.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <cli/exit_codes.h>
#include <surfsup/symbol_table.h>
#include <tempus/box_writer.h>
#include <tempus/renderer.h>
#include <tempus/scene.h>

#include "teaching.h"

namespace tempus::app {

// The exit codes: the one table of all four programs (cli/exit_codes.h).
using cli::EXIT_BAD_INPUT;
using cli::EXIT_ENVIRONMENT;
using cli::EXIT_INTERRUPTED;
using cli::EXIT_OK;
using cli::EXIT_TERMINATED;

// Changes to the scene as read, from the command line: a render option (the scene file's
// `option NAME VALUE`, checked against the same table), and the sampling and size of every
// distributed light's point-source set. The scene file is not touched.
struct SceneEdits {
  std::vector<std::string> options;           // "NAME=VALUE", each replacing or adding that option
  std::optional<surfsup::Sampling> sampling;  // nothing: as written
  std::optional<int> points;                  // n for every distributed light
};

struct RenderArgs {
  std::string scene;
  SceneEdits edits;
  std::string output;
  std::string records;
  std::string size;
  std::optional<int> box;
  int threads = 0;
  bool noShadows = false;
  std::optional<std::uint64_t> seed;
  BoxOrder order = BoxOrder::RowMajor;
  bool quiet = false;
  // The device path (docs/box-writer.md).
  DeviceLayout config = DeviceLayout::Default;
  ColourMapKind lut = ColourMapKind::Identity;
  std::string trace;             // record every word and box mark to this trace file
  bool unpacker = false;         // send the boxes through the byte unpacker
  std::string device = "local";  // where the device is: local (in this process) or unix:PATH
  bool window = false;           // show the boxes arriving in a window
  double hold = -1.0;     // after the render, keep the window this long (negative: until Escape)
  TeachingArgs teaching;  // --pace, --outlines, --frames, --gif, --view, --volumes (teaching.h)
  int scale = 1;          // with --window: window pixels per device pixel, 1 to 4
  bool inspect = false;   // with --window: ENTER prints the record under cursor 1
  bool paused = false;    // with --window: start paused (Space resumes, N steps)
};

struct PointsArgs {
  std::string scene;
  SceneEdits edits;
  std::optional<std::uint64_t> seed;
};

struct InspectArgs {
  std::string scene;
  SceneEdits edits;
  int x = 0, y = 0;
  bool trace = false;
  std::string size;
  bool noShadows = false;
  std::optional<std::uint64_t> seed;
};

// Loads and builds the scene, printing every diagnostic to stderr; nothing on error.
// With `table`, the symbol table read is kept there too.
// With `edits`, they are applied to the table read before the scene is built; an edit that is
// not valid is reported on stderr (naming the command-line option) and gives nothing.
std::optional<Scene> loadScene(const std::string& path, const SceneOverrides& overrides,
                               surfsup::SymbolTable* table = nullptr,
                               const SceneEdits* edits = nullptr);
// Parses "WxH"; false with a message on stderr when malformed.
bool parseSize(const std::string& text, SceneOverrides& overrides);
// --box N, 1 to MAX_BOX_SIDE, blamed on the command line.
bool parseBox(const std::optional<int>& box, SceneOverrides& overrides);

int runRender(const RenderArgs& args);
int runPoints(const PointsArgs& args);
int runInspect(const InspectArgs& args);

}  // namespace tempus::app
