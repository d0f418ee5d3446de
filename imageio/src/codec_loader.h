#pragma once
// Loads the image module (codec.h) the first time an image is read or written.
#include <string>

#include <fileio/output_file.h>

#include "codec.h"

namespace imageio::detail {

// The module's codec, loaded on the first call and kept until the program exits; nothing, with
// `why` saying what failed and where the module belongs, when it cannot be loaded.
const codec::Codec* loadCodec(std::string& why);

// loadCodec() for writing into `out`: when the module cannot be loaded `out` is failed (so it is
// never committed) and `error` is its error ("cannot write 'x.png': ...").
const codec::Codec* codecFor(fileio::OutputFile& out, std::string& error);

// The program's OutputFile as the module writes it: every call goes straight to the file.
class FileOutput final : public codec::Output {
 public:
  explicit FileOutput(fileio::OutputFile& file) : m_file(file) {}
  const std::string& path() const override { return m_file.path(); }
  bool writeAt(const void* data, std::size_t size, std::uint64_t offset) override {
    return m_file.writeAt(data, size, offset);
  }
  std::size_t readAt(void* data, std::size_t size, std::uint64_t offset) override {
    return m_file.readAt(data, size, offset);
  }
  std::uint64_t size() const override { return m_file.size(); }
  void fail(const std::string& why) override { m_file.fail(why); }
  const std::string& error() const override { return m_file.error(); }
  bool complete(std::string& error) override { return m_file.complete(error); }

 private:
  fileio::OutputFile& m_file;
};

}  // namespace imageio::detail
