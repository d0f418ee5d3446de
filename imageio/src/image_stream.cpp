// imageio's front for streamed output: the module's stream, writing into the program's
// OutputFile through an adapter that lives as long as the stream.
#include "imageio/image_stream.h"

#include "codec_loader.h"

namespace imageio {

namespace {

class ModuleStream final : public ImageStream {
 public:
  explicit ModuleStream(fileio::OutputFile& file) : m_output(file) {}
  bool start(const codec::Codec& codec, const StreamSpec& spec, std::string& error) {
    m_stream = codec.openStream(m_output, spec, error);
    return m_stream != nullptr;
  }
  bool write(int x0, int y0, int w, int h, const void* data, std::string& error) override {
    return m_stream->write(x0, y0, w, h, data, error);
  }
  bool finish(std::string& error) override { return m_stream->finish(error); }
  bool tiled() const override { return m_stream->tiled(); }

 private:
  detail::FileOutput m_output;
  std::unique_ptr<ImageStream> m_stream;  // declared after m_output: destroyed before it
};

}  // namespace

std::unique_ptr<ImageStream> ImageStream::open(fileio::OutputFile& file, const StreamSpec& spec,
                                               std::string& error) {
  const codec::Codec* codec = detail::codecFor(file, error);
  if (!codec) return nullptr;
  auto stream = std::make_unique<ModuleStream>(file);
  if (!stream->start(*codec, spec, error)) return nullptr;
  return stream;
}

}  // namespace imageio
