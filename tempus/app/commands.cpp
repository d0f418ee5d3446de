#include "commands.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string_view>

#include <surfsup/diagnostics.h>
#include <surfsup/options.h>
#include <surfsup/reader.h>
#include <tempus/frame_geometry.h>
#include <tempus/inspect.h>

namespace tempus::app {

namespace {

// Applies the command line's edits to the table read; false with a message on stderr.
bool applyEdits(const SceneEdits& edits, surfsup::SymbolTable& table) {
  for (const std::string& edit : edits.options) {
    const std::size_t eq = edit.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "tempus: error: --option '" << edit
                << "': expected NAME=VALUE, e.g. fusion=union\n";
      return false;
    }
    const std::string name = edit.substr(0, eq);
    const std::string value = edit.substr(eq + 1);
    const surfsup::OptionSpec* spec = surfsup::findOption(name);
    if (!spec) {
      std::cerr << "tempus: error: --option '" << edit << "': unknown option '" << name
                << "'; expected one of:";
      for (const surfsup::OptionSpec& o : surfsup::optionSpecs()) std::cerr << " " << o.name;
      std::cerr << "\n";
      return false;
    }
    if (const auto problem = surfsup::checkOptionValue(*spec, value)) {
      std::cerr << "tempus: error: --option '" << edit << "': " << *problem << "\n";
      return false;
    }
    auto it = std::find_if(table.options.begin(), table.options.end(),
                           [&](const surfsup::OptionValue& o) { return o.name == name; });
    if (it != table.options.end()) {
      it->value = value;
    } else {
      surfsup::OptionValue added;
      added.name = name;
      added.value = value;
      added.where.file = "--option";
      table.options.push_back(added);
    }
  }
  if (edits.points && (*edits.points < 1 || *edits.points > MAX_POINTS_PER_LIGHT)) {
    std::cerr << "tempus: error: --points " << *edits.points << ": expected 1 to "
              << MAX_POINTS_PER_LIGHT << "\n";
    return false;
  }
  for (surfsup::Light& light : table.lights) {
    if (light.kind != surfsup::LightKind::Distributed) continue;
    if (edits.sampling) light.sampling = *edits.sampling;
    if (edits.points) light.points = *edits.points;
  }
  return true;
}

}  // namespace

std::optional<Scene> loadScene(const std::string& path, const SceneOverrides& overrides,
                               surfsup::SymbolTable* tableOut, const SceneEdits* edits) {
  surfsup::SymbolTable local;
  surfsup::SymbolTable& table = tableOut ? *tableOut : local;
  surfsup::Diagnostics diagnostics;
  const bool ok = surfsup::load(path, table, diagnostics);
  std::optional<Scene> scene;
  if (ok && !diagnostics.hasErrors()) {
    if (edits && !applyEdits(*edits, table)) {
      std::cerr << diagnostics.str();
      return scene;
    }
    scene = buildScene(table, overrides, diagnostics);
  }
  std::cerr << diagnostics.str();
  return scene;
}

namespace {

// A side of --size: decimal digits only, read with an overflow check (never wrapped).
std::optional<long long> sizeSide(std::string_view text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  long long v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + (c - '0');
  }
  return v;
}

}  // namespace

bool parseSize(const std::string& text, SceneOverrides& overrides) {
  if (text.empty()) return true;
  const std::size_t x = text.find_first_of("xX");
  const auto digitsOnly = [](std::string_view t) {
    return !t.empty() && t.find_first_not_of("0123456789") == std::string_view::npos;
  };
  const std::string_view all(text);
  if (x == std::string::npos || !digitsOnly(all.substr(0, x)) || !digitsOnly(all.substr(x + 1))) {
    std::cerr << "tempus: error: --size '" << text << "': expected WxH, e.g. 512x512\n";
    return false;
  }
  const std::optional<long long> w = sizeSide(all.substr(0, x));
  const std::optional<long long> h = sizeSide(all.substr(x + 1));
  if (!w || !h || *w < 1 || *h < 1 || *w > MAX_RENDER_SIDE || *h > MAX_RENDER_SIDE) {
    std::cerr << "tempus: error: --size " << text << ": each side must be from 1 to "
              << MAX_RENDER_SIDE << "\n";
    return false;
  }
  overrides.width = int(*w);
  overrides.height = int(*h);
  return true;
}

bool parseBox(const std::optional<int>& box, SceneOverrides& overrides) {
  if (!box) return true;
  if (*box < 1 || *box > MAX_BOX_SIDE) {
    std::cerr << "tempus: error: --box " << *box << ": expected 1 to " << MAX_BOX_SIDE << "\n";
    return false;
  }
  overrides.boxSize = *box;
  return true;
}

int runPoints(const PointsArgs& args) {
  SceneOverrides overrides;
  overrides.seed = args.seed;
  auto scene = loadScene(args.scene, overrides, nullptr, &args.edits);
  if (!scene) return EXIT_BAD_INPUT;
  for (std::size_t l = 0; l < scene->lights.size(); ++l) {
    const SceneLight& light = scene->lights[l];
    const char* kind = light.kind == surfsup::LightKind::Point      ? "point"
                       : light.kind == surfsup::LightKind::Infinite ? "at infinity"
                                                                    : "distributed";
    std::printf("light %zu '%s' (%s): n = %d\n", l, light.name.c_str(), kind, light.n());
    if (light.atInfinity()) {
      std::printf("  direction %.17g %.17g %.17g\n", light.direction.x, light.direction.y,
                  light.direction.z);
      continue;
    }
    for (std::size_t k = 0; k < light.points.size(); ++k) {
      const Vec3& p = light.points[k];
      std::printf("  %zu %.17g %.17g %.17g\n", k, p.x, p.y, p.z);
    }
  }
  return EXIT_OK;
}

int runInspect(const InspectArgs& args) {
  SceneOverrides overrides;
  if (!parseSize(args.size, overrides)) return EXIT_BAD_INPUT;
  if (args.noShadows) overrides.shadows = false;
  overrides.seed = args.seed;
  auto scene = loadScene(args.scene, overrides, nullptr, &args.edits);
  if (!scene) return EXIT_BAD_INPUT;
  if (args.x < 0 || args.y < 0 || args.x >= scene->width || args.y >= scene->height) {
    std::cerr << "tempus: error: pixel (" << args.x << ", " << args.y << ") is outside the "
              << scene->width << "x" << scene->height << " image\n";
    return EXIT_BAD_INPUT;
  }
  const FrameGeometry geometry = prepareFrame(*scene);
  PrintingTrace trace(std::cout, *scene);
  trace.x = args.x;
  trace.y = args.y;
  const BufferBox box = renderCell(*scene, geometry, args.x, args.y, args.trace ? &trace : nullptr);
  printCellRecord(std::cout, *scene, box, args.x, args.y);
  return EXIT_OK;
}

}  // namespace tempus::app
