#include "host_io.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <memory>
#include <span>
#include <stdexcept>
#include <utility>

#include <fileio/commit_group.h>
#include <fileio/input_file.h>
#include <grinnell/protocol/number.h>
#include <imageio/image_io.h>

namespace gmr27 {

std::optional<std::string> readInput(const std::string& path, int& code) {
  fileio::InputText input =
      fileio::readInputFile(path, MAX_INPUT_BYTES, "the most gmr27 reads of one input");
  if (input.status == fileio::InputStatus::Ok) return std::move(input.text);
  printError(input.error);
  code = input.status == fileio::InputStatus::BadInput ? EXIT_BAD_INPUT : EXIT_RUNTIME;
  return std::nullopt;
}

bool parseSize(const std::string& text, int& width, int& height, std::string& error) {
  const std::size_t x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    std::size_t used = 0;
    width = std::stoi(text.substr(0, x), &used);
    if (used != x) throw std::invalid_argument("width");
    const std::string h = text.substr(x + 1);
    height = std::stoi(h, &used);
    if (used != h.size()) throw std::invalid_argument("height");
  } catch (const std::exception&) {
    error = "--size takes WxH, like 512x480, not '" + text + "'";
    return false;
  }
  if (width < 1 || height < 1 || width > 512 || height > 512) {
    error = "--size " + text + " is outside 1x1 to 512x512";
    return false;
  }
  return true;
}

namespace {

imageio::Image videoImage(const grinnell::device::Device& device, int width, int height) {
  const grinnell::device::VideoFrame frame = device.video();
  imageio::Image image;
  image.width = std::min(width, frame.width);
  image.height = std::min(height, frame.height);
  image.channels = 3;
  image.pixels = frame.window(width, height);
  // The video output is what went to the monitor: display codes, described as sRGB
  // (docs/gmr27.md, "What the image files say"). The colour maps are whatever the words loaded.
  // UNVERIFIED: no source describes the monitor; sRGB, the standard written for CRTs, is assumed.
  image.metadata.colourSpace = "sRGB";
  image.metadata.text = {
      {"Software", std::string("gmr27 ") + TEMPUS_VERSION},
      {"tempus:values",
       "the GMR-27's video output: the codes after the colour maps, as sent to the monitor"},
      {"tempus:colour-space", "sRGB: display codes (in OpenEXR divided by 255), not linear light"},
      {"tempus:device", "Grinnell GMR-27, configuration " + device.config().spec()},
      {"tempus:colour-map", "as the words loaded it"}};
  return image;
}

bool unnamed(const std::string& path) { return path.empty() || path == "-"; }

}  // namespace

bool writeVideo(const grinnell::device::Device& device, int width, int height,
                const std::string& path, std::string& error) {
  return writeVideoWith(device, width, height, path, {}, error);
}

bool writeVideoWith(const grinnell::device::Device& device, int width, int height,
                    const std::string& path, const std::vector<fileio::OutputFile*>& others,
                    std::string& error) {
  fileio::CommitGroup group;
  std::unique_ptr<fileio::OutputFile> video;
  if (!path.empty()) {
    video = fileio::OutputFile::create(path, error);
    if (!video || !imageio::writeImage(*video, videoImage(device, width, height), error))
      return false;
    group.add(*video);
  }
  for (fileio::OutputFile* o : others) group.add(*o);
  return group.commit(error);
}

bool refuseSameFile(const std::vector<fileio::NamedFile>& outputs,
                    const std::vector<fileio::NamedFile>& inputs) {
  std::vector<fileio::NamedFile> named;
  for (const fileio::NamedFile& f : outputs) {
    if (!unnamed(f.path)) named.push_back(f);
  }
  std::vector<fileio::NamedFile> read;
  for (const fileio::NamedFile& f : inputs) {
    if (!unnamed(f.path)) read.push_back(f);
  }
  const std::optional<std::string> same = fileio::findSameFile(named, read);
  if (same) printError(*same + "; nothing was written");
  return same.has_value();
}

// Replays the script's words, marks and reads into a sink in their order.
void feedScript(const grinnell::protocol::Script& script, grinnell::protocol::WordSink& sink) {
  std::size_t next = 0;
  const std::span<const grinnell::protocol::Word> words(script.words);
  for (const grinnell::protocol::Directive& d : script.directives) {
    if (d.wordOffset > next) {
      sink.write(words.subspan(next, d.wordOffset - next));
      next = d.wordOffset;
    }
    if (d.name == "read") {
      std::vector<grinnell::protocol::Word> buffer(d.count);
      sink.read(buffer);
    } else if (d.name == "box") {
      int v[5];
      for (int k = 0; k < 5; ++k)
        v[k] = int(*grinnell::protocol::parseNumber(d.args[std::size_t(k)].text));
      sink.mark({v[0], v[1], v[2], v[3], v[4]});
    }
  }
  if (next < words.size()) sink.write(words.subspan(next));
}

void printError(const std::string& message) { std::cerr << "gmr27: " << message << "\n"; }

}  // namespace gmr27
