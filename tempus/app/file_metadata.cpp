#include "file_metadata.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

#ifndef TEMPUS_VERSION
#error "TEMPUS_VERSION is defined by the build (tempus/CMakeLists.txt)"
#endif

namespace tempus::app {

namespace {

std::string sceneName(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

const char* colourMapName(ColourMapKind kind) { return COLOUR_MAP_NAMES[std::size_t(kind)].data(); }

const char* samplingName(surfsup::Sampling s) {
  return surfsup::SAMPLING_NAMES[std::size_t(s)].data();
}

const char* lightKindName(surfsup::LightKind k) {
  switch (k) {
    case surfsup::LightKind::Point: return "point";
    case surfsup::LightKind::Infinite: return "infinite";
    case surfsup::LightKind::Distributed: return "distributed";
  }
  return "point";
}

}  // namespace

std::string programVersion() { return std::string("tempus ") + TEMPUS_VERSION; }

imageio::Metadata videoMetadata(const std::string& scenePath, bool throughDevice,
                                DeviceLayout layout, ColourMapKind colourMap) {
  imageio::Metadata m;
  // UNVERIFIED: no source describes the monitor; sRGB, the standard written for CRTs, is assumed.
  m.colourSpace = "sRGB";
  m.text = {
      {"Software", programVersion()},
      {"tempus:scene", sceneName(scenePath)},
      {"tempus:values",
       "the GMR-27's video output: the codes after the colour maps, as sent to the monitor"},
      {"tempus:colour-space", "sRGB: display codes (in OpenEXR divided by 255), not linear light"}};
  if (throughDevice) {
    m.text.emplace_back("tempus:device", std::string("Grinnell GMR-27, ") +
                                             deviceLayoutName(layout) + " configuration");
    m.text.emplace_back("tempus:colour-map", colourMapName(colourMap));
  } else {
    m.text.emplace_back("tempus:device",
                        "none: the image is larger than the device's memory and bypassed it");
    m.text.emplace_back("tempus:colour-map", "none: codes lrint(255 x) of the clamped intensities");
  }
  return m;
}

imageio::Metadata recordsMetadata(const std::string& scenePath, const Scene& scene,
                                  const surfsup::SymbolTable& table) {
  imageio::Metadata m;
  m.text = {{"Software", programVersion()}, {"tempus:scene", sceneName(scenePath)}};
  // The camera as pbrt writes it: row-major matrices for column vectors (p' = M p). Camera space
  // has +x right, +y up and +z along the view; NDC (after dividing by w) has (0, 0) at the
  // image's top-left corner and (1, 1) at its bottom-right, and z 0 on the near plane, 1 at
  // infinity.
  const Camera& c = scene.camera;
  const Vec3 r = c.right(), u = c.up(), f = c.forward(), e = c.eye();
  const double tr = -(r.x * e.x + r.y * e.y + r.z * e.z);
  const double tu = -(u.x * e.x + u.y * e.y + u.z * e.z);
  const double tf = -(f.x * e.x + f.y * e.y + f.z * e.z);
  const double toCamera[16] = {r.x, r.y, r.z, tr, u.x, u.y, u.z, tu, f.x, f.y, f.z, tf, 0, 0, 0, 1};
  const glm::dvec2 centre = c.toScreen(Vec3(0.0, 0.0, 1.0));
  const double W = scene.width, H = scene.height, F = c.focal(), n = c.nearPlane();
  const double projection[16] = {
      F / W, 0, centre.x / W, 0, 0, -F / H, centre.y / H, 0, 0, 0, 1, -n, 0, 0, 1, 0};
  std::array<float, 16> camera{}, ndc{};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      camera[std::size_t(i * 4 + j)] = float(toCamera[i * 4 + j]);
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += projection[i * 4 + k] * toCamera[k * 4 + j];
      ndc[std::size_t(i * 4 + j)] = float(sum);
    }
  }
  m.matrices = {{"worldToCamera", camera}, {"worldToNDC", ndc}};
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const std::string key = "tempus:light" + std::to_string(i);
    const SceneLight& l = scene.lights[i];
    m.text.emplace_back(key + ".name", l.name);
    m.text.emplace_back(key + ".kind", lightKindName(l.kind));
    m.text.emplace_back(key + ".n", std::to_string(l.n()));
    const surfsup::Light* given = i < table.lights.size() ? &table.lights[i] : nullptr;
    const bool sampled = l.kind == surfsup::LightKind::Distributed && given;
    m.text.emplace_back(key + ".sampling",
                        sampled ? samplingName(given->sampling) : "none: one point");
  }
  return m;
}

}  // namespace tempus::app
