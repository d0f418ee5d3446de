#pragma once
// tempus render's teaching options (docs/teaching.md): the boxes' arrival paced (--pace SECONDS,
// or --pace vax for the cost model of the paper's VAX-11/780), box outlines and numbers on the
// overlay (--outlines), the arrival recorded (--frames DIR, --gif FILE), the false-colour views
// (--view) and shadow-volume wireframes (--volumes).
//
// The session is a BoxSink around the box writer: before each box it waits its pace, then the
// writer sends the box, then the outline's words follow, then the device's picture is recorded.
// After the last box the wireframes' words go before the writer's epilogue.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fileio/output_file.h>
#include <grinnell/device/device.h>
#include <grinnell/protocol/word_sink.h>
#include <imageio/image_io.h>
#include <tempus/box_sink.h>
#include <tempus/box_writer.h>
#include <tempus/frame_geometry.h>
#include <tempus/index_coder.h>
#include <tempus/scene.h>
#include <tempus/teaching/box_overlay.h>
#include <tempus/teaching/pace.h>
#include <tempus/teaching/teaching_views.h>
#include <tempus/teaching/vax_model.h>

namespace tempus::app {

struct TeachingArgs {
  std::string pace;  // "", SECONDS, vax or vax:SCALE (pace.h)
  bool outlines = false;
  std::string frames;   // a directory for one image per box
  std::string gif;      // an animated GIF of the arrival
  std::string view;     // teaching_views.h
  bool legend = false;  // the view's legend in the written files too (the window always has it)
  std::string volumes;  // OBJECT[:LIGHT[:POINT]]
};

// The largest number of boxes --gif keeps (each frame is held in memory until the end).
inline constexpr int MAX_GIF_FRAMES = 256;

// The options checked before the scene is read.
struct TeachingPlan {
  TeachingArgs args;
  Pace pace;
  std::optional<ViewSpec> view;
  std::vector<std::string> volumes;  // OBJECT, then LIGHT and POINT when given
  bool model = false;                // compute the VAX model's time even without --pace vax
  bool active() const;
  FrameOptions frameOptions() const;
  // The model counts the Sf and Sb records the paper's steps create, so the renderer must keep
  // them exactly (RenderOptions::exactRecords).
  bool exactRecords() const { return model || pace.kind == Pace::Kind::Vax; }
};
bool planTeaching(const TeachingArgs& args, TeachingPlan& plan, std::string& error);

// DIR/frame-0000.png, ...: at least four digits, more when the frame has more boxes.
std::string framePath(const std::string& dir, int index, int total);
// DIR/frames.txt, or empty without a frames folder.
std::string frameListPath(const std::string& dir);

class TeachingSession : public BoxSink {
 public:
  TeachingSession(const TeachingPlan& plan, const Scene& scene, const FrameGeometry& geometry);

  // Resolves names against the scene, puts the view's coder into `writer` and checks the writer
  // again, makes the frames directory. False with `error` and the exit code (2 bad input, 1 a
  // directory that cannot be made).
  bool bind(bool throughDevice, BoxWriterOptions& writer, std::string& error, int& exitCode);
  // What the session drives: the box writer, the words after each box, the device whose picture
  // is recorded, and how to wait (default: sleep); a wait that returns false (the run was
  // stopped) keeps the box from the writer.
  void attach(BoxSink& writer, grinnell::protocol::WordSink& words,
              const grinnell::device::Device& device, std::function<bool(double)> wait = {});

  void beginFrame(const Scene& scene, const std::vector<BoxPlace>& order) override;
  void deliver(const BoxPlace& place, const BufferBox& box) override;
  void endFrame() override;

  // Writes the frame list and the GIF into their outputs (null: not asked for), their content
  // ended but not committed: the render commits them with its other outputs. False with `error`.
  bool finish(fileio::OutputFile* frameList, fileio::OutputFile* gif, std::string& error);
  // The frames written so far (each its own file, committed as its box arrived), and where.
  int framesWritten() const { return m_framesWritten; }
  const std::string& framesFolder() const { return m_plan.args.frames; }
  // The model's time so far (with --pace vax or plan.model), by stage.
  const VaxTime& modelled() const { return m_model.frame(); }
  // "tempus: VAX-11/780 model: ..." for standard error.
  std::string modelSummary() const;
  // Called after each GIF frame is encoded (done, total); false stops the encoding, and finish
  // then fails with "stopped".
  void onGifFrame(std::function<bool(int, int)> frameDone) { m_gifFrame = std::move(frameDone); }
  // The view's coder (--view), or null.
  const IndexCoder* viewCoder() const { return m_coder.get(); }
  // The first error while writing frames, or empty.
  const std::string& error() const { return m_error; }

 private:
  void record();

  const TeachingPlan& m_plan;
  const Scene& m_scene;
  const FrameGeometry& m_geometry;
  BoxWriterOptions m_writer;
  std::unique_ptr<IndexCoder> m_coder;
  std::vector<DeviceSegment> m_wireframe;
  BoxSink* m_inner = nullptr;
  grinnell::protocol::WordSink* m_words = nullptr;
  const grinnell::device::Device* m_device = nullptr;
  std::function<bool(double)> m_wait;
  std::function<bool(int, int)> m_gifFrame;
  VaxFrameModel m_model;
  int m_delivered = 0, m_total = 0, m_framesWritten = 0;
  std::vector<std::string> m_frameLines;  // frames.txt
  std::vector<imageio::Image> m_gif;
  std::string m_error;
};

}  // namespace tempus::app
