// The browser page's module: the project's own libraries (surfsup, tempus, tempus::teaching,
// grinnell::protocol, grinnell::device) behind the few calls the page's worker makes
// (web/worker.js). Nothing here renders, codes or draws: each step is the library function the
// programs call.
//
// A frame is rendered whole, as `tempus render` renders it (buildScene, prepareFrame, renderFrame
// on one thread, the box writer), into a word buffer with a box mark per box; each box's words,
// its place and its VAX-11/780 model counts are kept. The device then receives the words box by
// box when the page's pace says so: the prologue at a restart, box k's words (then its outline's,
// from box_overlay.h, when asked), and after the last box the --volumes wireframe's vectors (when
// asked) and the writer's epilogue (a zoom). So the
// device sees the word stream the program sends, in the same order (docs/teaching.md, "The page").
// What a render leaves (the scene and its geometry, each box's words and counts) stays for what
// the page shows beside the picture: a cell's records, a box's words and its modelled cost.
// FIDELITY: the 1984 program sent each box as soon as it was computed; the page computes the frame
// first (a fraction of a second) and then paces the boxes, so that pause, step and restart work
// in a worker that cannot be interrupted while it renders.
#include <emscripten/bind.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <grinnell/device/config.h>
#include <grinnell/device/device.h>
#include <grinnell/device/device_sink.h>
#include <grinnell/protocol/disassembler.h>
#include <grinnell/protocol/word_sink.h>
#include <surfsup/options.h>
#include <surfsup/reader.h>
#include <tempus/box_writer.h>
#include <tempus/frame_geometry.h>
#include <tempus/inspect.h>
#include <tempus/renderer.h>
#include <tempus/scene.h>
#include <tempus/teaching/box_overlay.h>
#include <tempus/teaching/box_stats.h>
#include <tempus/teaching/pace.h>
#include <tempus/teaching/teaching_views.h>
#include <tempus/teaching/vax_model.h>
#include <tempus/teaching/volume_wireframe.h>

namespace {

using emscripten::val;
using grinnell::protocol::Word;

// One box as the frame delivered it: where its words lie in the frame's word buffer, and what
// the paper's algorithm did in it (for the VAX model).
struct RecordedBox {
  tempus::BoxPlace place;
  std::size_t begin = 0, end = 0;
  tempus::BoxStats stats;
};

// Keeps nothing: for timing frames as the native frame benchmark does (bench/bench_frames.h).
class DiscardingSink : public tempus::BoxSink {
 public:
  void deliver(const tempus::BoxPlace&, const tempus::BufferBox&) override {}
};

// The renderer's sink: the box writer into the word buffer, with each box's range and counts.
class FrameRecorder : public tempus::BoxSink {
 public:
  FrameRecorder(const tempus::Scene& scene, const tempus::FrameGeometry& geometry,
                grinnell::protocol::WordBuffer& words, const tempus::BoxWriterOptions& options)
      : m_scene(scene), m_geometry(geometry), m_words(words), m_writer(words, options) {}

  void beginFrame(const tempus::Scene& scene, const std::vector<tempus::BoxPlace>& order) override {
    m_writer.beginFrame(scene, order);
    prologueEnd = m_words.words.size();
  }
  void deliver(const tempus::BoxPlace& place, const tempus::BufferBox& box) override {
    RecordedBox r;
    r.place = place;
    r.begin = m_words.words.size();
    r.stats = tempus::countBoxOperations(m_scene, m_geometry, box);
    m_writer.deliver(place, box);
    r.end = m_words.words.size();
    boxes.push_back(r);
  }
  void endFrame() override { m_writer.endFrame(); }
  const tempus::BoxWriter& writer() const { return m_writer; }

  std::size_t prologueEnd = 0;
  std::vector<RecordedBox> boxes;

 private:
  const tempus::Scene& m_scene;
  const tempus::FrameGeometry& m_geometry;
  grinnell::protocol::WordBuffer& m_words;
  tempus::BoxWriter m_writer;
};

std::string lightSampling(surfsup::Sampling s) {
  return std::string(surfsup::SAMPLING_NAMES[std::size_t(s)]);
}

class Page {
 public:
  // Reads `path` (relative to the module's working folder, /scenes, so `include` resolves as it
  // does for the programs run from the repository) and applies the page's edits, an object whose
  // fields are tempus render's scene edits: options [[NAME, VALUE], ...] (--option), points and
  // sampling for every distributed light (--points, --sampling; 0 and "" leave them), box
  // (--box; 0 leaves the scene's), and lights, one entry per light of the scene in its order,
  // {points, sampling, seed}, the same edits for that light alone (0, "" and "" leave them; a
  // seed is what --seed takes). With a string `text`, that text is the file `path` (the page's
  // own scene, scene.surf) and only the files it includes are read from the folder. Returns the
  // diagnostics as the programs print them; the scene is usable when ok() is true. A scene that
  // fails leaves the last good one (its frame, records and words) as it was.
  std::string load(const std::string& path, val edits) {
    Loaded last{std::move(m_table), std::move(m_scene),      std::move(m_geometry),
                std::move(m_boxes), std::move(m_fileLights), m_fileFusion};
    std::string diagnostics = read(path, edits);
    m_ok = m_scene.has_value();
    if (!m_ok) {
      m_table = std::move(last.table);
      m_scene = std::move(last.scene);
      m_geometry = std::move(last.geometry);
      m_boxes = std::move(last.boxes);
      m_fileLights = std::move(last.fileLights);
      m_fileFusion = last.fileFusion;
    }
    return diagnostics;
  }
  bool ok() const { return m_ok; }

 private:
  struct Loaded {
    surfsup::SymbolTable table;
    std::optional<tempus::Scene> scene;
    std::unique_ptr<tempus::FrameGeometry> geometry;
    std::vector<RecordedBox> boxes;
    std::vector<surfsup::Light> fileLights;
    std::string fileFusion;
  };
  std::string read(const std::string& path, val edits) {
    m_scene.reset();
    m_geometry.reset();
    m_boxes.clear();
    m_table = surfsup::SymbolTable{};
    m_fileLights.clear();
    surfsup::Diagnostics diagnostics;
    const val text = edits["text"];
    bool read = false;
    if (text.isString()) {
      const std::string own = text.as<std::string>();
      const surfsup::FileReader disk = surfsup::diskReader();
      const surfsup::FileReader reader = [&](const std::string& file,
                                             std::string& error) -> std::optional<std::string> {
        if (file == path) return own;
        return disk(file, error);
      };
      read = surfsup::load(path, reader, m_table, diagnostics);
    } else {
      read = surfsup::load(path, m_table, diagnostics);
    }
    if (!read) {
      // What surfsup check prints on standard error for the file: the diagnostics and the count.
      const int n = diagnostics.errorCount();
      return diagnostics.str() + path + ": " + std::to_string(n) +
             (n == 1 ? " error\n" : " errors\n");
    }
    if (diagnostics.hasErrors()) return diagnostics.str();
    m_fileLights = m_table.lights;
    m_fileFusion = m_table.option("fusion");
    std::string edited = applyEdits(edits["options"], edits["points"].as<int>(),
                                    edits["sampling"].as<std::string>());
    if (edits["lights"].isArray()) edited += applyLightEdits(edits["lights"]);
    if (!edited.empty()) return diagnostics.str() + edited;
    tempus::SceneOverrides overrides;
    if (const int box = edits["box"].as<int>(); box > 0) overrides.boxSize = box;
    m_scene = tempus::buildScene(m_table, overrides, diagnostics);
    return diagnostics.str();
  }

 public:
  bool scene() const { return m_scene.has_value(); }

  // Renders the loaded scene as tempus render would with `settings`: order (--order), config
  // (--config: default, maryland), lut (--lut: identity, gamma, invert) and view (--view: "" for
  // the picture, or objects, darkness[:LIGHT], regions[:LIGHT], flags:OBJECT[:LIGHT[:POINT]]).
  // and volumes (--volumes: "" for none, or OBJECT[:LIGHT[:POINT]]). Returns "" or why the frame
  // cannot go through the device.
  std::string render(val settings) {
    const std::string order = settings["order"].as<std::string>();
    const std::string config = settings["config"].as<std::string>();
    const std::string lut = settings["lut"].as<std::string>();
    m_boxes.clear();
    tempus::BoxOrder boxOrder;
    if (!m_scene) return "no scene is loaded";
    if (!tempus::parseBoxOrder(order, boxOrder)) return "unknown order '" + order + "'";
    if (!tempus::parseDeviceLayout(config, m_options.layout))
      return "unknown configuration '" + config + "'";
    if (!tempus::parseColourMapKind(lut, m_options.colourMap))
      return "unknown colour map '" + lut + "'";
    m_options.zoom = tempus::displayZoom(m_table);
    m_options.indexCoder = nullptr;
    m_coder.reset();
    m_view.reset();
    if (const auto refusal = tempus::boxWriterRefusal(m_scene->width, m_scene->height, m_options))
      return *refusal;
    m_wireframe.clear();
    const std::string volumes =
        settings["volumes"].isString() ? settings["volumes"].as<std::string>() : "";
    std::vector<std::string> volumeParts;
    if (!volumes.empty()) {
      std::string error;
      if (!tempus::parseVolumesSpec(volumes, volumeParts, error)) return error;
    }
    // As tempus render prepares it: the world-space volumes kept when they are to be drawn.
    tempus::FrameOptions frameOptions;
    frameOptions.keepSolids = !volumes.empty();
    m_geometry =
        std::make_unique<tempus::FrameGeometry>(tempus::prepareFrame(*m_scene, frameOptions));
    const std::string view = settings["view"].isString() ? settings["view"].as<std::string>() : "";
    if (!view.empty()) {
      // As tempus render --view makes it: the view's coder in the box writer (teaching_views.h).
      tempus::ViewSpec spec;
      std::string error;
      if (!tempus::parseViewSpec(view, spec, error)) return "--view: " + error;
      m_coder = tempus::attachViewCoder(spec, *m_scene, *m_geometry, m_options, error);
      if (!m_coder) return error;
      m_view = spec;
    }
    if (!volumes.empty()) {
      // As tempus render --volumes makes it (volume_wireframe.h); its vectors follow the last box.
      // FIDELITY: beyond 1984, for teaching (the 1984 program never drew its volumes).
      std::string error;
      auto wireframe = tempus::volumesWireframe(*m_scene, *m_geometry, volumeParts, error);
      if (!wireframe) return error;
      m_wireframe = std::move(*wireframe);
    }
    m_words = grinnell::protocol::WordBuffer{};
    FrameRecorder recorder(*m_scene, *m_geometry, m_words, m_options);
    tempus::RenderOptions options;
    options.threads = 1;
    options.order = boxOrder;
    options.exactRecords = true;  // the VAX model counts the paper's records
    tempus::renderFrame(*m_scene, *m_geometry, recorder, options);
    if (!recorder.writer().ok()) return recorder.writer().error();
    m_prologueEnd = recorder.prologueEnd;
    m_boxes = std::move(recorder.boxes);
    m_model.begin(*m_scene, *m_geometry, m_options);
    return "";
  }

  // A fresh device of the frame's configuration with the frame's prologue executed.
  void restart() {
    m_device = std::make_unique<grinnell::device::Device>(
        m_options.layout == tempus::DeviceLayout::Maryland ? grinnell::device::Config::maryland()
                                                           : grinnell::device::Config::standard());
    m_events = 0;
    m_device->setEventHandler([this](const grinnell::device::Event&) { ++m_events; });
    send(0, m_prologueEnd);
  }
  // Box k of the delivery order to the device, then its outline and number when `outline`.
  void deliver(int k, bool outline) {
    const RecordedBox& b = m_boxes.at(std::size_t(k));
    send(b.begin, b.end);
    if (outline) sink().write(tempus::boxOutlineWords(b.place, m_scene->height, m_options.layout));
  }
  // What follows the last box: the --volumes wireframe's vectors, then what the writer sends (the
  // zoom/pan card's words, or nothing), in tempus render's order, so a zoom magnifies them too.
  void finish() {
    if (!m_wireframe.empty()) sink().write(tempus::segmentWords(m_wireframe, m_options.layout));
    send(m_boxes.empty() ? m_prologueEnd : m_boxes.back().end, m_words.words.size());
  }
  // The wireframe's segments (0: no edge of the volumes asked for is in view, or none asked).
  int wireframeSegments() const { return int(m_wireframe.size()); }
  // The wireframe's words as gmr27 disasm lists them, one a line (in a trace they follow the last
  // box's words, before the epilogue).
  std::string wireframeListing() const {
    std::string out;
    if (m_wireframe.empty()) return out;
    for (const Word w : tempus::segmentWords(m_wireframe, m_options.layout))
      out += grinnell::protocol::disassemble(w) + "\n";
    return out;
  }

  int boxCount() const { return int(m_boxes.size()); }
  // Box k of the order: its index and pixels (image coordinates, y from the top), its words, and
  // the seconds the VAX model gives it (box 0 also the frame's set-up and prologue), with or
  // without its outline's words, as tempus render --pace vax waits.
  val box(int k, bool outline) const {
    const RecordedBox& b = m_boxes.at(std::size_t(k));
    const tempus::PixelRect& r = b.place.rect;
    const std::size_t outlineWords =
        outline ? tempus::boxOutlineWords(b.place, m_scene->height, m_options.layout).size() : 0;
    tempus::BoxStats stats = b.stats;
    stats.words = (b.end - b.begin) + outlineWords;
    val out = val::object();
    out.set("index", b.place.index);
    out.set("x", r.x0);
    out.set("y", r.y0);
    out.set("w", r.x1 - r.x0);
    out.set("h", r.y1 - r.y0);
    out.set("words", double(stats.words));
    out.set("seconds", m_model.seconds(stats, k == 0));
    return out;
  }
  // The scene as loaded: its size and each light's n and sampling (what the page shows beside the
  // caption, and what the knobs start from).
  val describe() const {
    val out = val::object();
    if (!m_scene) return out;
    out.set("width", m_scene->width);
    out.set("height", m_scene->height);
    out.set("boxSize", m_scene->boxSize);
    out.set("fusion", m_table.option("fusion"));
    out.set("fileFusion", m_fileFusion);
    out.set("fileBoxSize", m_table.boxSize);
    val lights = val::array();
    for (const surfsup::Light& l : m_table.lights) {
      val light = val::object();
      light.set("name", l.name);
      light.set("distributed", l.kind == surfsup::LightKind::Distributed);
      light.set("points", l.points);
      light.set("sampling", lightSampling(l.sampling));
      light.set("seed", std::to_string(l.seed));
      // As the scene file has it, before the page's edits: the paper's numbers for a figure.
      const surfsup::Light& f = m_fileLights.at(lights["length"].as<std::size_t>());
      light.set("filePoints", f.points);
      light.set("fileSampling", lightSampling(f.sampling));
      light.set("fileSeed", std::to_string(f.seed));
      lights.call<void>("push", light);
    }
    out.set("lights", lights);
    // The objects that cast shadows, whose volumes --volumes can draw.
    val casters = val::array();
    for (std::size_t o = 0; m_geometry && o < m_scene->objects.size(); ++o) {
      std::string error;
      if (tempus::findCaster(*m_scene, *m_geometry, int(o), error))
        casters.call<void>("push", m_scene->objects[o].name);
    }
    out.set("casters", casters);
    out.set("zoom", int(m_options.zoom.factor));
    return out;
  }

  // The record of cell (X, Y) (Y from the top) exactly as `tempus inspect SCENE X Y` prints it
  // with the same edits: the cell rendered alone (renderCell) and printed (printCellRecord).
  // FIDELITY: beyond 1984, for teaching (a 1984 host read the cursor back from the device).
  std::string inspect(int x, int y) const {
    if (!m_scene || !m_geometry) return "no frame is rendered\n";
    if (x < 0 || y < 0 || x >= m_scene->width || y >= m_scene->height) {
      return "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
             std::to_string(m_scene->width) + "x" + std::to_string(m_scene->height) + " image\n";
    }
    const tempus::BufferBox cell = tempus::renderCell(*m_scene, *m_geometry, x, y);
    std::ostringstream out;
    tempus::printCellRecord(out, *m_scene, cell, x, y);
    return out.str();
  }

  // FIDELITY: beyond 1984, for teaching: the box's words listed and costed.
  // Box k's words as `gmr27 disasm` lists them in a trace: its box mark as a comment, then one
  // disassembled word a line (the page's box writer never selects the byte unpacker, so every
  // word is a command).
  std::string boxListing(int k) const {
    const RecordedBox& b = m_boxes.at(std::size_t(k));
    const tempus::PixelRect& r = b.place.rect;
    std::string out = "; box " + std::to_string(b.place.index) + ": x " + std::to_string(r.x0) +
                      " y " + std::to_string(r.y0) + " w " + std::to_string(r.x1 - r.x0) + " h " +
                      std::to_string(r.y1 - r.y0) + "\n";
    for (std::size_t i = b.begin; i < b.end; ++i)
      out += grinnell::protocol::disassemble(m_words.words[i]) + "\n";
    return out;
  }

  // What the VAX-11/780 model gives box k (its own words, without an outline's) by stage, as
  // the program adds it up for --pace vax, and the frame's whole figure in the words the program
  // prints (tempus::vaxModelSummary).
  val boxCost(int k) const {
    const RecordedBox& b = m_boxes.at(std::size_t(k));
    tempus::BoxStats stats = b.stats;
    stats.words = b.end - b.begin;
    const tempus::VaxTime t = tempus::vaxBoxTime(stats);
    val out = val::object();
    out.set("tiling", t.tiling);
    out.set("shadows", t.shadows);
    out.set("shading", t.shading);
    out.set("display", t.display);
    out.set("total", t.total());
    out.set("text", "box " + std::to_string(b.place.index) + ": " +
                        tempus::formatDuration(t.total()) + " (tiling " +
                        tempus::formatDuration(t.tiling) + ", shadows " +
                        tempus::formatDuration(t.shadows) + ", shading " +
                        tempus::formatDuration(t.shading) + ", display " +
                        tempus::formatDuration(t.display) + ")");
    return out;
  }
  std::string frameCost() const {
    tempus::VaxFrameModel frame = m_model;
    for (std::size_t k = 0; k < m_boxes.size(); ++k) {
      tempus::BoxStats stats = m_boxes[k].stats;
      stats.words = m_boxes[k].end - m_boxes[k].begin;
      frame.add(stats, k == 0);
    }
    return tempus::vaxModelSummary(frame.frame(), int(m_boxes.size()));
  }

  // The legend of the frame's view: each index the view uses with its palette colour and what it
  // means (docs/teaching.md, "Views for teaching"); empty for the picture.
  val legend() const {
    val out = val::array();
    if (!m_coder || !m_view) return out;
    const std::vector<tempus::PaletteColour>& palette = m_coder->palette();
    const auto entry = [&](std::size_t index, const std::string& meaning) {
      if (index >= palette.size()) return;
      val e = val::object();
      e.set("index", int(index));
      e.set("r", int(palette[index].r));
      e.set("g", int(palette[index].g));
      e.set("b", int(palette[index].b));
      e.set("meaning", meaning);
      out.call<void>("push", e);
    };
    namespace vi = tempus::view_index;
    const std::size_t last = palette.size() - 1;
    switch (m_view->kind) {
      case tempus::ViewKind::Objects:
        entry(0, "nothing tiled");
        for (std::size_t k = 0; k < m_scene->objects.size(); ++k)
          entry(k + 1, "object " + std::to_string(k) + " '" + m_scene->objects[k].name + "'");
        break;
      case tempus::ViewKind::Regions:
        entry(vi::LIT, "lit (dl = 0)");
        entry(vi::PENUMBRA, "penumbra (0 < dl < n)");
        entry(vi::UMBRA, "umbra (dl = n)");
        entry(last, "nothing tiled");
        break;
      case tempus::ViewKind::Flags:
        entry(vi::NO_FLAGS, "neither level set");
        entry(vi::SF_ONLY, "Sf only");
        entry(vi::SB_ONLY, "Sb only");
        entry(vi::BOTH, "both: inside the volume");
        entry(vi::CASTER_DARK, "the caster's own face, dark");
        entry(vi::CASTER_LIT, "the caster's own face, lit");
        entry(last, "nothing tiled");
        break;
      case tempus::ViewKind::Darkness: {
        std::string error;
        int n = 0;
        if (m_view->light.empty()) {
          for (const tempus::SceneLight& l : m_scene->lights) n += l.n();
        } else if (const auto l = tempus::findLight(*m_scene, m_view->light, error)) {
          n = m_scene->lights[std::size_t(*l)].n();
        }
        // Beyond the map's levels the view scales dl (docs/teaching.md); the legend then names
        // the map's entries.
        const std::size_t levels = std::min<std::size_t>(std::size_t(n), last - 1);
        const std::size_t step = std::max<std::size_t>(1, levels / 16);
        const auto name = [&](std::size_t i) {
          if (levels == std::size_t(n)) return "dl " + std::to_string(i);
          return "dl about " + std::to_string((i * std::size_t(n) + levels / 2) / levels) +
                 " (scaled)";
        };
        for (std::size_t i = 0; i <= levels; i += step) entry(i, name(i));
        if (levels % step != 0) entry(levels, name(levels));
        entry(last, "nothing tiled");
        break;
      }
    }
    return out;
  }

  // The milliseconds of `repeats` frames of the loaded scene timed as the native benchmark
  // frame/<scene>_1thread times them: prepareFrame and renderFrame on one thread, boxes kept in a
  // pool between frames, nothing done with them. For docs/performance.md, by hand.
  val timeFrames(int repeats) const {
    val out = val::array();
    if (!m_scene) return out;
    DiscardingSink sink;
    tempus::BoxPool pool;
    tempus::RenderOptions options;
    options.pool = &pool;
    for (int i = 0; i < repeats; ++i) {
      const auto start = std::chrono::steady_clock::now();
      const tempus::FrameGeometry geometry = tempus::prepareFrame(*m_scene);
      tempus::renderFrame(*m_scene, geometry, sink, options);
      out.call<void>("push", std::chrono::duration<double, std::milli>(
                                 std::chrono::steady_clock::now() - start)
                                 .count());
    }
    return out;
  }

  // The device's video output as RGBA rows from the top (VideoFrame, the programs' picture).
  val video() {
    const grinnell::device::VideoFrame frame = m_device->video();
    m_rgba.resize(std::size_t(frame.width) * std::size_t(frame.height) * 4);
    for (std::size_t i = 0, n = frame.rgb.size() / 3; i < n; ++i) {
      for (int c = 0; c < 3; ++c)
        m_rgba[4 * i + std::size_t(c)] = frame.rgb[3 * i + std::size_t(c)];
      m_rgba[4 * i + 3] = 255;
    }
    m_videoWidth = frame.width;
    m_videoHeight = frame.height;
    return val(emscripten::typed_memory_view(m_rgba.size(), m_rgba.data()));
  }
  int videoWidth() const { return m_videoWidth; }
  int videoHeight() const { return m_videoHeight; }
  // The events the device counted since the restart (the writer's words should cause none).
  double events() const { return double(m_events); }

 private:
  grinnell::device::DeviceSink sink() { return grinnell::device::DeviceSink(*m_device); }
  void send(std::size_t begin, std::size_t end) {
    if (end > begin) sink().write(std::span<const Word>(m_words.words.data() + begin, end - begin));
  }

  // The page's edits on the table read, checked as tempus render checks its options. Returns ""
  // or the errors, one a line.
  std::string applyEdits(val options, int points, const std::string& sampling) {
    std::string errors;
    const int count = options["length"].as<int>();
    for (int i = 0; i < count; ++i) {
      const std::string name = options[i][0].as<std::string>(),
                        value = options[i][1].as<std::string>();
      const surfsup::OptionSpec* spec = surfsup::findOption(name);
      const std::optional<std::string> problem = spec
                                                     ? surfsup::checkOptionValue(*spec, value)
                                                     : std::optional<std::string>("unknown option");
      if (problem) {
        errors += "page: error: option " + name + " " + value + ": " + *problem + "\n";
        continue;
      }
      surfsup::OptionValue edited{name, value, {}};
      edited.where.file = "page";
      bool replaced = false;
      for (surfsup::OptionValue& o : m_table.options) {
        if (o.name != name) continue;
        o = edited;
        replaced = true;
      }
      if (!replaced) m_table.options.push_back(edited);
    }
    if (points < 0 || points > surfsup::MAX_POINTS_PER_LIGHT)
      errors += "page: error: points " + std::to_string(points) + ": expected 1 to " +
                std::to_string(surfsup::MAX_POINTS_PER_LIGHT) + "\n";
    const bool knownSampling = sampling.empty() || sampling == "random" || sampling == "lattice" ||
                               sampling == "stratified";
    if (!knownSampling)
      errors +=
          "page: error: sampling '" + sampling + "': expected random, lattice or stratified\n";
    for (surfsup::Light& light : m_table.lights) {
      if (light.kind != surfsup::LightKind::Distributed) continue;
      if (points > 0) light.points = points;
      if (sampling == "random") light.sampling = surfsup::Sampling::Random;
      if (sampling == "lattice") light.sampling = surfsup::Sampling::Lattice;
      if (sampling == "stratified") light.sampling = surfsup::Sampling::Stratified;
    }
    return errors;
  }

  // One edit per light, in the scene's order; checked as tempus render checks --points,
  // --sampling and --seed. Returns "" or the errors, one a line.
  std::string applyLightEdits(val lights) {
    std::string errors;
    const std::size_t count = lights["length"].as<std::size_t>();
    for (std::size_t l = 0; l < count && l < m_table.lights.size(); ++l) {
      surfsup::Light& light = m_table.lights[l];
      const val e = lights[l];
      const std::string where =
          "page: error: light " + std::to_string(l) + " '" + light.name + "': ";
      const int points = e["points"].isNumber() ? e["points"].as<int>() : 0;
      const std::string sampling = e["sampling"].isString() ? e["sampling"].as<std::string>() : "";
      const std::string seed = e["seed"].isString() ? e["seed"].as<std::string>() : "";
      if (points < 0 || points > surfsup::MAX_POINTS_PER_LIGHT)
        errors += where + "points " + std::to_string(points) + ": expected 1 to 65536\n";
      std::uint64_t seedValue = 0;
      bool seedOk = true;
      if (!seed.empty()) {
        seedOk = seed.find_first_not_of("0123456789") == std::string::npos && seed.size() <= 19;
        if (seedOk)
          seedValue = std::stoull(seed);
        else
          errors += where + "seed '" + seed + "': expected a whole number of at most 19 digits\n";
      }
      if (!sampling.empty() && sampling != "random" && sampling != "lattice" &&
          sampling != "stratified") {
        errors += where + "sampling '" + sampling + "': expected random, lattice or stratified\n";
      }
      if (light.kind != surfsup::LightKind::Distributed) continue;
      if (points > 0) light.points = points;
      if (sampling == "random") light.sampling = surfsup::Sampling::Random;
      if (sampling == "lattice") light.sampling = surfsup::Sampling::Lattice;
      if (sampling == "stratified") light.sampling = surfsup::Sampling::Stratified;
      if (!seed.empty() && seedOk) light.seed = seedValue;
    }
    return errors;
  }

  surfsup::SymbolTable m_table;
  std::optional<tempus::Scene> m_scene;
  std::unique_ptr<tempus::FrameGeometry> m_geometry;
  tempus::BoxWriterOptions m_options;
  grinnell::protocol::WordBuffer m_words;
  std::size_t m_prologueEnd = 0;
  std::vector<RecordedBox> m_boxes;
  tempus::VaxFrameModel m_model;  // the frame's set-up and the prologue's words, before box 0
  std::vector<surfsup::Light> m_fileLights;     // the lights as read, before the edits
  std::string m_fileFusion;                     // the fusion rule as read
  std::unique_ptr<tempus::IndexCoder> m_coder;  // the frame's view, when one is asked for
  std::optional<tempus::ViewSpec> m_view;
  std::vector<tempus::DeviceSegment> m_wireframe;  // the --volumes wireframe, when one is asked for
  bool m_ok = false;                               // the last load succeeded
  std::unique_ptr<grinnell::device::Device> m_device;
  std::uint64_t m_events = 0;
  std::vector<std::uint8_t> m_rgba;
  int m_videoWidth = 0, m_videoHeight = 0;
};

}  // namespace

// The module's fixed memory maximum (-sMAXIMUM_MEMORY), in bytes.
double maximumMemory() { return double(TEMPUS_PAGE_MAXIMUM_MEMORY); }

EMSCRIPTEN_BINDINGS(tempus_page) {
  emscripten::function("maximumMemory", &maximumMemory);
  emscripten::class_<Page>("Page")
      .constructor<>()
      .function("load", &Page::load)
      .function("scene", &Page::scene)
      .function("ok", &Page::ok)
      .function("render", &Page::render)
      .function("restart", &Page::restart)
      .function("deliver", &Page::deliver)
      .function("finish", &Page::finish)
      .function("wireframeSegments", &Page::wireframeSegments)
      .function("wireframeListing", &Page::wireframeListing)
      .function("boxCount", &Page::boxCount)
      .function("box", &Page::box)
      .function("describe", &Page::describe)
      .function("inspect", &Page::inspect)
      .function("boxListing", &Page::boxListing)
      .function("boxCost", &Page::boxCost)
      .function("frameCost", &Page::frameCost)
      .function("legend", &Page::legend)
      .function("video", &Page::video)
      .function("videoWidth", &Page::videoWidth)
      .function("videoHeight", &Page::videoHeight)
      .function("events", &Page::events)
      .function("timeFrames", &Page::timeFrames);
}
