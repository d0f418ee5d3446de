// The teaching views as colour-map indices and palettes (see teaching_views.h).
//
// Models: the modified depth buffer's records as pictures: object pointers, darkness levels, the
// umbra and penumbra, and one volume's Sf and Sb point source levels.
// Sources: the paper, "A Modified Depth-Buffer", "Mathematical Model Of The Penumbra Effect"
// (step (4): "If shadow face affects this pixel ... Z_sf < Z_pixel or Z_sb > Z_pixel").
// Not emulated: nothing of 1984 (FIDELITY: teaching views go beyond the paper).
#include "tempus/teaching/teaching_views.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include <surfsup/colour.h>

#include "tempus/encode8.h"
#include "tempus/shadows.h"

namespace tempus {

namespace {

bool allDigits(const std::string& s) {
  return !s.empty() && s.size() < 10 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

PaletteColour code(const Vec3& rgb) { return {encode8(rgb.r), encode8(rgb.g), encode8(rgb.b)}; }

PaletteColour rgb8(int r, int g, int b) {
  return {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)};
}

// The darkness ramp from lit (t = 0, pale) through orange and red to the umbra (t = 1, deep blue).
PaletteColour ramp(double t) {
  static const double stops[5][3] = {
      {255, 244, 214}, {250, 190, 80}, {225, 90, 60}, {140, 40, 120}, {25, 30, 110}};
  const double x = std::clamp(t, 0.0, 1.0) * 4.0;
  const int k = std::min(3, int(x));
  const double f = x - k;
  PaletteColour c;
  std::uint8_t* out[3] = {&c.r, &c.g, &c.b};
  for (int i = 0; i < 3; ++i)
    *out[i] = std::uint8_t(std::lround(stops[k][i] + f * (stops[k + 1][i] - stops[k][i])));
  return c;
}

// The darkness level of cell i for one light (0 where there is no Sf record).
unsigned darknessOf(const BufferBox& box, int light, std::size_t cell) {
  const std::size_t r = box.record(light, cell);
  return (box.flags[r] & SF_EXISTS) ? box.darkness[r] : 0u;
}

// The legends' longest list (the rest of a ramp or of the objects is left out).
constexpr std::size_t LEGEND_LINES = 12;

// A name in the device's character set (040-0137): capitals, other characters as '?'.
std::string capitals(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    const unsigned char up = (u >= 'a' && u <= 'z') ? static_cast<unsigned char>(u - 'a' + 'A') : u;
    out.push_back(up >= 040 && up <= 0137 ? char(up) : '?');
  }
  return out;
}

class ObjectsView : public IndexCoder {
 public:
  ObjectsView(const Scene& scene, std::size_t mapSize) : m_entries(mapSize - 1) {
    m_palette.push_back(rgb8(0, 0, 0));  // the background
    const std::size_t shown = std::min(scene.objects.size(), m_entries);
    for (std::size_t k = 0; k < shown; ++k) {
      // Hues a golden angle apart, so neighbouring objects differ.
      m_palette.push_back(code(surfsup::hsvToRgb(double(k) * 137.50776, 0.55, 0.9)));
      if (k < LEGEND_LINES) m_legend.push_back({unsigned(k + 1), capitals(scene.objects[k].name)});
    }
    m_legend.push_back({0, "NOTHING"});
  }
  const std::vector<PaletteColour>& palette() const override { return m_palette; }
  std::vector<LegendEntry> legend() const override { return m_legend; }
  void indices(const BufferBox& box, const PixelRect& r,
               std::vector<unsigned>& out) const override {
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        const int o = box.object[box.index(x, y)];
        out.push_back(o < 0 ? 0u : 1u + unsigned(std::size_t(o) % m_entries));
      }
    }
  }

 private:
  std::size_t m_entries;
  std::vector<PaletteColour> m_palette;
  std::vector<LegendEntry> m_legend;
};

// Darkness and regions: the chosen lights (one, or all).
class LevelsView : public IndexCoder {
 public:
  LevelsView(ViewKind kind, const Scene& scene, std::vector<int> lights, std::size_t mapSize)
      : m_kind(kind), m_lights(std::move(lights)), m_background(unsigned(mapSize - 1)) {
    for (int l : m_lights) m_total += unsigned(scene.lights[std::size_t(l)].n());
    for (int l : m_lights) m_n.push_back(unsigned(scene.lights[std::size_t(l)].n()));
    if (kind == ViewKind::Darkness) {
      // FIDELITY: index dl itself when the map has room for every level (n up to 254 or 4094);
      // otherwise dl scaled to the map's levels, rounded.
      m_levels = std::min(m_total, m_background - 1);
      for (unsigned i = 0; i <= m_levels; ++i)
        m_palette.push_back(ramp(m_levels ? double(i) / m_levels : 0.0));
    } else {
      m_palette = {rgb8(240, 230, 190), rgb8(230, 120, 40), rgb8(40, 50, 140)};
    }
    m_palette.resize(mapSize - 1, rgb8(0, 0, 0));
    m_palette.push_back(rgb8(0, 0, 0));  // the background, the map's last entry
  }
  const std::vector<PaletteColour>& palette() const override { return m_palette; }
  std::vector<LegendEntry> legend() const override {
    std::vector<LegendEntry> out;
    if (m_kind == ViewKind::Darkness) {
      // Every level, or LEGEND_LINES - 1 evenly spaced steps of a longer ramp.
      const unsigned steps = std::min(m_levels, unsigned(LEGEND_LINES) - 1);
      for (unsigned j = 0; j <= steps; ++j) {
        const unsigned i = steps ? unsigned(std::lround(double(j) * m_levels / steps)) : 0u;
        const unsigned dl =
            m_levels == m_total ? i : unsigned(std::lround(double(i) * m_total / m_levels));
        out.push_back({i, (m_levels == m_total ? "DL " : "DL ABOUT ") + std::to_string(dl)});
      }
    } else {
      out = {{view_index::LIT, "LIT (DL 0)"},
             {view_index::PENUMBRA, "PENUMBRA"},
             {view_index::UMBRA, m_lights.size() == 1 ? "UMBRA (DL " + std::to_string(m_n[0]) + ")"
                                                      : "UMBRA OF EVERY LIGHT"}};
    }
    out.push_back({m_background, "NOTHING"});
    return out;
  }
  void indices(const BufferBox& box, const PixelRect& r,
               std::vector<unsigned>& out) const override {
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        const std::size_t i = box.index(x, y);
        out.push_back(box.object[i] < 0 ? m_background : cellIndex(box, i));
      }
    }
  }

 private:
  unsigned cellIndex(const BufferBox& box, std::size_t i) const {
    if (m_kind == ViewKind::Darkness) {
      unsigned dl = 0;
      for (int l : m_lights) dl += darknessOf(box, l, i);
      if (m_levels == m_total) return dl;
      return unsigned(std::lround(double(dl) * m_levels / double(m_total)));
    }
    bool all = true, none = true;
    for (std::size_t k = 0; k < m_lights.size(); ++k) {
      const unsigned dl = darknessOf(box, m_lights[k], i);
      if (dl != 0) none = false;
      if (dl < m_n[k]) all = false;
    }
    return none ? view_index::LIT : all ? view_index::UMBRA : view_index::PENUMBRA;
  }

  ViewKind m_kind;
  std::vector<int> m_lights;
  std::vector<unsigned> m_n;
  unsigned m_total = 0, m_levels = 0, m_background;
  std::vector<PaletteColour> m_palette;
};

// The Sf and Sb point source levels of one volume, by the paper's test at each centre.
class FlagsView : public IndexCoder {
 public:
  FlagsView(const VolumeOnScreen& volume, std::size_t mapSize)
      : m_volume(volume), m_background(unsigned(mapSize - 1)) {
    m_palette = {rgb8(200, 200, 200), rgb8(80, 160, 230), rgb8(230, 200, 60),
                 rgb8(200, 50, 50),   rgb8(110, 20, 20),  rgb8(120, 120, 120)};
    m_palette.resize(mapSize - 1, rgb8(0, 0, 0));
    m_palette.push_back(rgb8(0, 0, 0));
  }
  const std::vector<PaletteColour>& palette() const override { return m_palette; }
  std::vector<LegendEntry> legend() const override {
    return {{view_index::NO_FLAGS, "NO FLAG"},
            {view_index::SF_ONLY, "SF ONLY"},
            {view_index::SB_ONLY, "SB ONLY"},
            {view_index::BOTH, "SF AND SB: IN THE VOLUME"},
            {view_index::CASTER_DARK, "CASTER, FACING AWAY"},
            {view_index::CASTER_LIT, "CASTER, FACING THE POINT"},
            {m_background, "NOTHING"}};
  }
  void indices(const BufferBox& box, const PixelRect& r,
               std::vector<unsigned>& out) const override {
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) out.push_back(cellIndex(box, x, y));
    }
  }

 private:
  unsigned cellIndex(const BufferBox& box, int x, int y) const {
    const std::size_t i = box.index(x, y);
    const int object = box.object[i];
    if (object < 0) return m_background;
    if (object == m_volume.object) {
      // The caster decides its own cells by its face's orientation to the point source.
      const std::size_t f = std::size_t(box.face[i]);
      return f < m_volume.lit.size() && m_volume.lit[f] ? view_index::CASTER_LIT
                                                        : view_index::CASTER_DARK;
    }
    const double px = x + 0.5, py = y + 0.5, wCell = box.w[i];
    const double tol = SHADOW_DEPTH_TOLERANCE * wCell;
    bool sf = false, sb = false;
    for (const VolumeFace& f : m_volume.faces) {
      if (!ownsCentre(f.poly, px, py)) continue;
      const double wFace = f.poly.depth.a * px + f.poly.depth.row(py);
      if (f.front && wFace > wCell + tol) sf = true;   // Z_sf < Z_pixel
      if (!f.front && wFace < wCell - tol) sb = true;  // Z_sb > Z_pixel
    }
    return sf && sb ? view_index::BOTH
           : sf     ? view_index::SF_ONLY
           : sb     ? view_index::SB_ONLY
                    : view_index::NO_FLAGS;
  }

  const VolumeOnScreen& m_volume;
  unsigned m_background;
  std::vector<PaletteColour> m_palette;
};

std::string quotedNames(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", '" : "'") + names[i] + "'";
  return s.empty() ? "none" : s;
}

}  // namespace

std::vector<std::string> splitColons(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t colon = text.find(':', start);
    parts.push_back(text.substr(start, colon - start));
    if (colon == std::string::npos) return parts;
    start = colon + 1;
  }
}

std::string viewForms() {
  std::string list;
  for (std::size_t k = 0; k < VIEW_FORMS.size(); ++k) {
    if (k > 0) list += k + 1 == VIEW_FORMS.size() ? " or " : ", ";
    list += std::string(VIEW_FORMS[k].name) + VIEW_FORMS[k].fields;
  }
  return list;
}

namespace {

// The view whose word is `word`, or nothing.
std::optional<ViewKind> viewKindNamed(const std::string& word) {
  for (std::size_t k = 0; k < VIEW_FORMS.size(); ++k) {
    if (word == VIEW_FORMS[k].name) return ViewKind(k);
  }
  return std::nullopt;
}

}  // namespace

bool parseViewSpec(const std::string& text, ViewSpec& out, std::string& error) {
  const std::vector<std::string> parts = splitColons(text);
  const std::optional<ViewKind> kind = viewKindNamed(parts[0]);
  out = ViewSpec{};
  const std::string expected = "expected " + viewForms();
  if (kind == ViewKind::Objects && parts.size() == 1) {
    out.kind = ViewKind::Objects;
  } else if ((kind == ViewKind::Darkness || kind == ViewKind::Regions) && parts.size() <= 2) {
    out.kind = *kind;
    if (parts.size() == 2) out.light = parts[1];
  } else if (kind == ViewKind::Flags && parts.size() >= 2 && parts.size() <= 4 &&
             !parts[1].empty()) {
    out.kind = ViewKind::Flags;
    out.object = parts[1];
    if (parts.size() >= 3) out.light = parts[2];
    if (parts.size() == 4) out.point = parts[3];
  } else {
    error = "--view '" + text + "': " + expected;
    return false;
  }
  if ((parts.size() >= 2 && out.kind != ViewKind::Flags && out.light.empty()) ||
      (out.kind == ViewKind::Flags && parts.size() >= 3 &&
       (out.light.empty() || (parts.size() == 4 && out.point.empty())))) {
    error = "--view '" + text + "': an empty field; " + expected;
    return false;
  }
  return true;
}

std::optional<int> findLight(const Scene& scene, const std::string& text, std::string& error) {
  std::vector<std::string> names;
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    if (scene.lights[l].name == text) return int(l);
    names.push_back(scene.lights[l].name);
  }
  if (allDigits(text) && std::stoul(text) < scene.lights.size()) return int(std::stoul(text));
  error = "no light '" + text + "': the scene's lights are " + quotedNames(names) +
          " (or their numbers, from 0)";
  return std::nullopt;
}

std::optional<int> findObject(const Scene& scene, const std::string& text, std::string& error) {
  std::vector<std::string> names;
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    if (scene.objects[o].name == text) return int(o);
    names.push_back(scene.objects[o].name);
  }
  if (allDigits(text) && std::stoul(text) < scene.objects.size()) return int(std::stoul(text));
  error = "no object '" + text + "': the scene's objects are " + quotedNames(names) +
          " (or their numbers, from 0)";
  return std::nullopt;
}

std::optional<std::size_t> findCaster(const Scene& scene, const FrameGeometry& geometry, int object,
                                      std::string& error) {
  const std::string& name = scene.objects[std::size_t(object)].name;
  if (!scene.shadows) {
    error = "object '" + name + "' casts no shadow: shadows are off";
    return std::nullopt;
  }
  for (std::size_t c = 0; c < geometry.casters.size(); ++c) {
    if (geometry.casters[c] == object) return c;
  }
  error = "object '" + name + "' casts no shadow (it is not a caster)";
  return std::nullopt;
}

std::unique_ptr<IndexCoder> makeViewCoder(const ViewSpec& spec, const Scene& scene,
                                          const FrameGeometry& geometry, std::size_t mapSize,
                                          std::string& error) {
  if (spec.kind == ViewKind::Objects) return std::make_unique<ObjectsView>(scene, mapSize);
  if (scene.lights.empty()) {
    error = "the view needs a light and the scene has none";
    return nullptr;
  }
  std::optional<int> light = 0;
  if (!spec.light.empty() && !(light = findLight(scene, spec.light, error))) return nullptr;
  if (spec.kind != ViewKind::Flags) {
    std::vector<int> lights;
    if (spec.light.empty()) {
      for (std::size_t l = 0; l < scene.lights.size(); ++l) lights.push_back(int(l));
    } else {
      lights.push_back(*light);
    }
    return std::make_unique<LevelsView>(spec.kind, scene, lights, mapSize);
  }
  const std::optional<int> object = findObject(scene, spec.object, error);
  if (!object) return nullptr;
  const std::optional<std::size_t> caster = findCaster(scene, geometry, *object, error);
  if (!caster) return nullptr;
  if (scene.volumes != VolumeMode::Paper) {
    error =
        "the flags view shows the paper's Sf and Sb levels, not counted volumes (option volumes)";
    return nullptr;
  }
  const int n = scene.lights[std::size_t(*light)].n();
  int point = 0;
  if (!spec.point.empty()) {
    if (!allDigits(spec.point) || std::stol(spec.point) >= n) {
      error = "no point source '" + spec.point + "' of light '" +
              scene.lights[std::size_t(*light)].name + "': it has " + std::to_string(n) +
              " (0 to " + std::to_string(n - 1) + ")";
      return nullptr;
    }
    point = int(std::stol(spec.point));
  }
  return std::make_unique<FlagsView>(geometry.volumes[geometry.volumeIndex(*caster, *light, point)],
                                     mapSize);
}

std::unique_ptr<IndexCoder> attachViewCoder(const ViewSpec& spec, const Scene& scene,
                                            const FrameGeometry& geometry, BoxWriterOptions& writer,
                                            std::string& error) {
  writer.indexCoder = nullptr;
  const std::size_t mapSize = writer.layout == DeviceLayout::Default ? 256 : 4096;
  std::unique_ptr<IndexCoder> coder = makeViewCoder(spec, scene, geometry, mapSize, error);
  if (!coder) {
    error = "--view: " + error;
    return nullptr;
  }
  writer.indexCoder = coder.get();
  if (const auto refusal = boxWriterRefusal(scene.width, scene.height, writer)) {
    error = *refusal;
    writer.indexCoder = nullptr;
    return nullptr;
  }
  return coder;
}

}  // namespace tempus
