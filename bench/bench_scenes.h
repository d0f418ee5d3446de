#pragma once
// Scenes written in memory for the benchmarks and the ray-tracing peer's test: Figure 15 with any
// number of point sources, loaded with the figure scenes' includes from the source tree.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <surfsup/reader.h>
#include <tempus/scene.h>

namespace bench {

// Loads `text` as a scene file in scenes/ (so its includes are the figure scenes' own).
inline tempus::Scene sceneFromText(const std::string& text,
                                   const tempus::SceneOverrides& overrides = {}) {
  const std::string dir = std::string(TEMPUS_SOURCE_DIR) + "/scenes/";
  const surfsup::FileReader disk = surfsup::diskReader();
  const surfsup::FileReader reader = [&](const std::string& path,
                                         std::string& error) -> std::optional<std::string> {
    if (path == dir + "bench.surf") return text;
    return disk(path, error);
  };
  surfsup::SymbolTable table;
  surfsup::Diagnostics d;
  if (!surfsup::load(dir + "bench.surf", reader, table, d)) throw std::runtime_error(d.str());
  auto scene = tempus::buildScene(table, overrides, d);
  if (!scene) throw std::runtime_error(d.str());
  return std::move(*scene);
}

// Figure 15's box and light with n point sources, under the union fusion or the paper's Max rule.
inline std::string fig15With(int n, bool unite) {
  std::string s =
      "include \"figures/parallelepiped.surf\"\n"
      "light lamp distributed lamp-half-side rotate x 180 translate 0 0 2 intensity hsv 0 0 4.5 "
      "points " +
      std::to_string(n) + " seed 15\n";
  if (unite) s += "option fusion union\n";
  return s;
}

}  // namespace bench
