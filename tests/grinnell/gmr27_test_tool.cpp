// A helper for the gmr27 program tests (run as a subprocess by CTest):
//   gmr27_test_tool check IMAGE SPEC     compare an image's decoded pixels with a hand-written
//                                        description (size, fill, rect lines; rows from the top)
//   gmr27_test_tool truncate IN OUT N    copy the first N bytes of IN to OUT
//   gmr27_test_tool flip IN OUT OFFSET   copy IN to OUT with the byte at OFFSET inverted
//   gmr27_test_tool inset SHOT PICTURE S a window screenshot SHOT shows PICTURE at its bottom
//                                        left, each pixel as an S x S square (S = 1 and the same
//                                        size: the same pixels)
//   gmr27_test_tool hold-send SOCKET RAW a raw link client: HELLO and the raw words of RAW in WORDS
//                                        messages, sent without waiting for READY; prints "sent"
//                                        once every send() returned, then holds the connection
//                                        open until the server closes it
//   gmr27_test_tool videocut TRACE N OUT the device's whole video output after the first N words
//                                        of the trace, written to OUT: a replay cut there
//   gmr27_test_tool boxcut TRACE B OUT   the same, cut just before the trace's box mark B (from
//                                        0): the first B boxes complete
// Exit 0 when the check holds (or the copy was made, or the words were sent), 1 otherwise.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <grinnell/device/device.h>
#include <grinnell/device/device_sink.h>
#include <grinnell/trace/trace_reader.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <imageio/image_io.h>

namespace {

// The link's framing (docs/live.md, "The link protocol"), written out here on purpose: this
// client knows only the documented bytes.
void putHeader(std::vector<unsigned char>& out, int type, std::size_t length) {
  const unsigned char h[12] = {'G',
                               '2',
                               '7',
                               'L',
                               1,
                               static_cast<unsigned char>(type),
                               0,
                               0,
                               static_cast<unsigned char>(length & 0xff),
                               static_cast<unsigned char>((length >> 8) & 0xff),
                               static_cast<unsigned char>((length >> 16) & 0xff),
                               static_cast<unsigned char>(length >> 24)};
  out.insert(out.end(), h, h + 12);
}

int holdSend(const std::string& socketPath, const std::string& rawPath) {
  std::ifstream in(rawPath, std::ios::binary);
  const std::vector<unsigned char> words((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  if (!in.is_open() || in.bad() || words.size() % 2 != 0) {
    std::cerr << "cannot read " << rawPath << " as raw words\n";
    return 1;
  }
  std::vector<unsigned char> bytes;
  putHeader(bytes, 1, 4);  // HELLO, flags 0
  bytes.insert(bytes.end(), 4, 0);
  for (std::size_t at = 0; at < words.size(); at += 2 * 65536) {
    const std::size_t n = std::min<std::size_t>(words.size() - at, 2 * 65536);
    putHeader(bytes, 4, n);  // WORDS
    bytes.insert(bytes.end(), words.begin() + std::ptrdiff_t(at),
                 words.begin() + std::ptrdiff_t(at + n));
  }
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un sa{};
  sa.sun_family = AF_UNIX;
  std::snprintf(sa.sun_path, sizeof sa.sun_path, "%s", socketPath.c_str());
  if (fd < 0 || ::connect(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    std::cerr << "cannot connect to " << socketPath << "\n";
    return 1;
  }
  for (std::size_t at = 0; at < bytes.size();) {
    const ssize_t n = ::send(fd, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
    if (n <= 0) {
      std::cerr << "the server closed the connection while the words were sent\n";
      return 1;
    }
    at += std::size_t(n);
  }
  std::cout << "sent" << std::endl;
  char sink[4096];
  while (::recv(fd, sink, sizeof sink, 0) > 0) {}
  ::close(fd);
  return 0;
}

int check(const std::string& imagePath, const std::string& specPath) {
  std::string error;
  const std::optional<imageio::Image> image = imageio::readImage(imagePath, error);
  if (!image) {
    std::cerr << error << "\n";
    return 1;
  }
  std::ifstream spec(specPath);
  if (!spec) {
    std::cerr << "cannot read " << specPath << "\n";
    return 1;
  }
  int width = 0, height = 0;
  std::vector<int> want;
  std::string line;
  int lineNo = 0;
  while (std::getline(spec, line)) {
    ++lineNo;
    const std::size_t semicolon = line.find(';');
    if (semicolon != std::string::npos) line.resize(semicolon);
    std::istringstream in(line);
    std::string what;
    if (!(in >> what)) continue;
    int c0 = 0, r0 = 0, c1 = 0, r1 = 0, r = 0, g = 0, b = 0;
    if (what == "size" && in >> width >> height) {
      want.assign(std::size_t(width) * std::size_t(height) * 3, 0);
      continue;
    }
    if (what == "fill" && in >> r >> g >> b) {
      c0 = r0 = 0;
      c1 = width - 1;
      r1 = height - 1;
    } else if (!(what == "rect" && in >> c0 >> r0 >> c1 >> r1 >> r >> g >> b)) {
      std::cerr << specPath << ":" << lineNo << ": cannot read '" << line << "'\n";
      return 1;
    }
    for (int y = r0; y <= r1; ++y) {
      for (int x = c0; x <= c1; ++x) {
        const std::size_t i = 3 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
        if (i + 2 >= want.size()) {
          std::cerr << specPath << ":" << lineNo << ": outside the image\n";
          return 1;
        }
        want[i] = r;
        want[i + 1] = g;
        want[i + 2] = b;
      }
    }
  }
  if (image->width != width || image->height != height || image->channels < 3) {
    std::cerr << imagePath << " is " << image->width << "x" << image->height << " with "
              << image->channels << " channels; expected " << width << "x" << height << " RGB\n";
    return 1;
  }
  long wrong = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = image->row(y) + std::size_t(x) * std::size_t(image->channels);
      const int* q = want.data() + 3 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
      if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) {
        if (wrong < 5) {
          std::cerr << "pixel (" << x << ", " << y << ") is (" << int(p[0]) << ", " << int(p[1])
                    << ", " << int(p[2]) << "), expected (" << q[0] << ", " << q[1] << ", " << q[2]
                    << ")\n";
        }
        ++wrong;
      }
    }
  }
  if (wrong) std::cerr << wrong << " pixels differ\n";
  return wrong ? 1 : 0;
}

int inset(const std::string& shotPath, const std::string& picturePath, int scale) {
  std::string error;
  const std::optional<imageio::Image> shot = imageio::readImage(shotPath, error);
  const std::optional<imageio::Image> pic =
      shot ? imageio::readImage(picturePath, error) : std::nullopt;
  if (!shot || !pic) {
    std::cerr << error << "\n";
    return 1;
  }
  if (scale < 1 || shot->channels != 3 || pic->channels != 3 || pic->width * scale > shot->width ||
      pic->height * scale > shot->height) {
    std::cerr << picturePath << " (" << pic->width << "x" << pic->height << ") at scale " << scale
              << " does not fit in " << shotPath << " (" << shot->width << "x" << shot->height
              << ")\n";
    return 1;
  }
  const int top = shot->height - pic->height * scale;  // the picture's top row in the shot
  long wrong = 0;
  for (int y = 0; y < pic->height * scale; ++y) {
    for (int x = 0; x < pic->width * scale; ++x) {
      const std::uint8_t* p = shot->row(top + y) + 3 * std::size_t(x);
      const std::uint8_t* q = pic->row(y / scale) + 3 * std::size_t(x / scale);
      if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) {
        if (wrong < 5) {
          std::cerr << "shot pixel (" << x << ", " << top + y << ") is (" << int(p[0]) << ", "
                    << int(p[1]) << ", " << int(p[2]) << "), the picture's (" << x / scale << ", "
                    << y / scale << ") is (" << int(q[0]) << ", " << int(q[1]) << ", " << int(q[2])
                    << ")\n";
        }
        ++wrong;
      }
    }
  }
  if (wrong) std::cerr << wrong << " pixels differ\n";
  return wrong ? 1 : 0;
}

// A device sink that takes the first `cut` words only.
// The device, fed the first `cut` words of the trace, or (`atMark`) the words before its box mark
// number `cut` (counted from 0): the first `cut` boxes complete and nothing of the next.
class CutSink : public grinnell::device::DeviceSink {
 public:
  CutSink(grinnell::device::Device& d, std::uint64_t cut, bool atMark)
      : DeviceSink(d), m_left(cut), m_atMark(atMark) {}
  using DeviceSink::write;
  void write(std::span<const grinnell::protocol::Word> words) override {
    if (m_atMark) {
      if (!m_reached) DeviceSink::write(words);
      return;
    }
    const std::size_t n = std::size_t(std::min<std::uint64_t>(m_left, words.size()));
    if (n > 0) DeviceSink::write(words.first(n));
    m_left -= n;
  }
  void mark(const grinnell::protocol::BoxMark&) override {
    if (m_atMark && m_marks++ == m_left) m_reached = true;
  }
  std::size_t read(std::span<grinnell::protocol::Word> out) override {
    return (m_atMark ? !m_reached : m_left > 0) ? DeviceSink::read(out) : 0;
  }
  // What of the cut the trace did not reach (marks: 0 once the mark was seen).
  std::uint64_t left() const { return m_atMark ? (m_reached ? 0 : 1) : m_left; }

 private:
  std::uint64_t m_left;
  bool m_atMark;
  std::uint64_t m_marks = 0;
  bool m_reached = false;
};

int videoCut(const std::string& tracePath, std::uint64_t cut, const std::string& outPath,
             bool atMark) {
  std::ifstream in(tracePath, std::ios::binary);
  const grinnell::trace::TraceReadResult head = grinnell::trace::readTraceHeader(in);
  if (!head.headerOk) {
    std::cerr << tracePath << ": " << head.error << "\n";
    return 1;
  }
  std::string error;
  const std::optional<grinnell::device::Config> config =
      grinnell::device::Config::parse(head.header.config, error);
  if (!config) {
    std::cerr << error << "\n";
    return 1;
  }
  grinnell::device::Device device(*config);
  CutSink sink(device, cut, atMark);
  const grinnell::trace::TraceReadResult body = grinnell::trace::readTraceBody(in, head, sink);
  if (!body.ok || sink.left() > 0) {
    const std::string what =
        atMark ? "no box mark " + std::to_string(cut) : "fewer words than " + std::to_string(cut);
    std::cerr << tracePath << ": " << (body.ok ? what : body.error) << "\n";
    return 1;
  }
  const grinnell::device::VideoFrame frame = device.video();
  imageio::Image image;
  image.width = frame.width;
  image.height = frame.height;
  image.channels = 3;
  image.pixels = frame.rgb;
  if (!imageio::writeImage(outPath, image, error)) {
    std::cerr << error << "\n";
    return 1;
  }
  return 0;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool spit(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  return bool(out);
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  if (a.size() == 3 && a[0] == "check") return check(a[1], a[2]);
  if (a.size() == 3 && a[0] == "hold-send") return holdSend(a[1], a[2]);
  if (a.size() == 4 && a[0] == "truncate") {
    const std::string bytes = slurp(a[1]);
    return spit(a[2], bytes.substr(0, std::stoul(a[3]))) ? 0 : 1;
  }
  if (a.size() == 4 && a[0] == "flip") {
    std::string bytes = slurp(a[1]);
    const std::size_t at = std::stoul(a[3]);
    if (at >= bytes.size()) return 1;
    bytes[at] = char(~bytes[at]);
    return spit(a[2], bytes) ? 0 : 1;
  }
  if (a.size() == 4 && a[0] == "inset") return inset(a[1], a[2], std::stoi(a[3]));
  if (a.size() == 4 && a[0] == "videocut") return videoCut(a[1], std::stoull(a[2]), a[3], false);
  if (a.size() == 4 && a[0] == "boxcut") return videoCut(a[1], std::stoull(a[2]), a[3], true);
  std::cerr << "usage: gmr27_test_tool check IMAGE SPEC | truncate IN OUT N | flip IN OUT OFFSET | "
               "inset SHOT PICTURE SCALE | videocut TRACE N OUT | boxcut TRACE B OUT\n";
  return 1;
}
