// check_tool: what the program tests need beside the programs themselves. Images are compared by
// their decoded pixels, never by file bytes; trace files are damaged on purpose.
//
//   check_tool same A B            A and B have the same size and the same pixels
//   check_tool complement A B      every byte of B is 255 minus that byte of A
//   check_tool levels A N          every byte is a multiple of 255 / (N - 1), at most N values
//   check_tool size A W H          A is W x H
//   check_tool truncate IN OUT N   OUT is IN without its last N bytes
//   check_tool corrupt IN OUT K    OUT is IN with byte K inverted
//   check_tool meta A NAME VALUE   A's header has the text NAME = VALUE (NAME colour-space: its
//                                  colour space); VALUE "-" means A has no NAME
//   check_tool ndc R.exr X Y       the records' world point P at pixel (X, Y) goes through the
//                                  header's worldToNDC to the pixel's centre ((X + 0.5) / W,
//                                  (Y + 0.5) / H), and through worldToCamera to z = the record Z
//
// Exit codes: 0 the check holds, 1 it does not (what differs is printed), 2 usage or a file that
// cannot be read or written.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <imageio/image_io.h>

namespace {

std::optional<imageio::Image> load(const std::string& path) {
  std::string error;
  std::optional<imageio::Image> image = imageio::readImage(path, error);
  if (!image) std::cerr << "check_tool: " << error << "\n";
  return image;
}

bool sameShape(const imageio::Image& a, const imageio::Image& b) {
  if (a.width == b.width && a.height == b.height && a.channels == b.channels) return true;
  std::cerr << "check_tool: the images differ in shape: " << a.width << "x" << a.height << "x"
            << a.channels << " and " << b.width << "x" << b.height << "x" << b.channels << "\n";
  return false;
}

// Counts the bytes where want(a) != b and reports the first.
int compare(const imageio::Image& a, const imageio::Image& b, bool complement) {
  if (!sameShape(a, b)) return 1;
  std::size_t bad = 0, first = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const unsigned want = complement ? 255u - a.pixels[i] : a.pixels[i];
    if (b.pixels[i] != want && bad++ == 0) first = i;
  }
  if (bad == 0) return 0;
  const std::size_t px = first / std::size_t(a.channels);
  std::cerr << "check_tool: " << bad << " of " << a.pixels.size()
            << " bytes differ; the first at pixel (" << px % std::size_t(a.width) << ", "
            << px / std::size_t(a.width) << ") channel " << first % std::size_t(a.channels) << ": "
            << unsigned(a.pixels[first]) << " and " << unsigned(b.pixels[first])
            << (complement ? " (expected the complement)" : "") << "\n";
  return 1;
}

int levels(const imageio::Image& a, int n) {
  if (n < 2 || 255 % (n - 1) != 0) {
    std::cerr << "check_tool: levels takes N with 255 divisible by N - 1 (2, 4, 16, 256)\n";
    return 2;
  }
  const unsigned step = 255u / unsigned(n - 1);
  std::set<unsigned> seen;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    if (a.pixels[i] % step != 0) {
      std::cerr << "check_tool: byte " << i << " is " << unsigned(a.pixels[i])
                << ", not a multiple of " << step << "\n";
      return 1;
    }
    seen.insert(a.pixels[i]);
  }
  std::cout << seen.size() << " levels\n";
  return int(seen.size()) <= n ? 0 : 1;
}

std::optional<std::string> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "check_tool: cannot read '" << path << "'\n";
    return std::nullopt;
  }
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  if (!out.flush()) {
    std::cerr << "check_tool: cannot write '" << path << "'\n";
    return 2;
  }
  return 0;
}

int usage() {
  std::cerr
      << "usage: check_tool same|complement A B | levels A N | size A W H | truncate IN OUT N | "
         "corrupt IN OUT K\n";
  return 2;
}

int meta(const std::string& path, const std::string& name, const std::string& value) {
  std::string error;
  const std::optional<imageio::Metadata> m = imageio::readMetadata(path, error);
  if (!m) {
    std::cerr << "check_tool: " << error << "\n";
    return 2;
  }
  std::optional<std::string> found;
  if (name == "colour-space") {
    if (!m->colourSpace.empty()) found = m->colourSpace;
  } else {
    for (const auto& [k, v] : m->text) {
      if (k == name) found = v;
    }
  }
  if (value == "-" ? !found : found == value) return 0;
  std::cerr << "check_tool: " << path << ": " << name << " is "
            << (found ? "'" + *found + "'" : "absent") << ", not "
            << (value == "-" ? "absent" : "'" + value + "'") << "\n";
  return 1;
}

// p' = M p for a row-major 4x4 matrix, divided by w.
std::array<double, 3> apply(const std::array<float, 16>& m, double x, double y, double z) {
  double out[4];
  for (int i = 0; i < 4; ++i)
    out[i] = m[std::size_t(i * 4)] * x + m[std::size_t(i * 4 + 1)] * y +
             m[std::size_t(i * 4 + 2)] * z + m[std::size_t(i * 4 + 3)];
  return {out[0] / out[3], out[1] / out[3], out[2] / out[3]};
}

int ndc(const std::string& path, int x, int y) {
  std::string error;
  const std::optional<imageio::Metadata> m = imageio::readMetadata(path, error);
  const std::optional<imageio::ChannelImage> records =
      m ? imageio::readExr(path, error) : std::nullopt;
  if (!records) {
    std::cerr << "check_tool: " << error << "\n";
    return 2;
  }
  const std::array<float, 16>* toNdc = nullptr;
  const std::array<float, 16>* toCamera = nullptr;
  for (const auto& [k, v] : m->matrices) {
    if (k == "worldToNDC") toNdc = &v;
    if (k == "worldToCamera") toCamera = &v;
  }
  const imageio::Channel* px = records->find("P.x");
  const imageio::Channel* py = records->find("P.y");
  const imageio::Channel* pz = records->find("P.z");
  const imageio::Channel* depth = records->find("Z");
  if (!toNdc || !toCamera || !px || !py || !pz || !depth) {
    std::cerr << "check_tool: " << path
              << " lacks worldToNDC, worldToCamera or a channel P.x P.y P.z Z\n";
    return 1;
  }
  const std::size_t i = std::size_t(y) * std::size_t(records->width) + std::size_t(x);
  const double wx = px->floats[i], wy = py->floats[i], wz = pz->floats[i];
  const std::array<double, 3> n = apply(*toNdc, wx, wy, wz);
  const std::array<double, 3> c = apply(*toCamera, wx, wy, wz);
  const double u = (x + 0.5) / records->width, v = (y + 0.5) / records->height;
  // The matrices and the records are floats: agreement to a small part of a pixel.
  const double tolerance = 0.05 / std::max(records->width, records->height);
  const bool ok = std::abs(n[0] - u) < tolerance && std::abs(n[1] - v) < tolerance && n[2] > 0.0 &&
                  n[2] < 1.0 &&
                  std::abs(c[2] - depth->floats[i]) < 1e-4 * std::abs(depth->floats[i]);
  if (ok) return 0;
  std::cerr << "check_tool: pixel (" << x << ", " << y << "): NDC " << n[0] << " " << n[1] << " "
            << n[2] << ", expected " << u << " " << v << "; camera z " << c[2] << ", record Z "
            << depth->floats[i] << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  if (a.empty()) return usage();
  const std::string& cmd = a[0];
  if ((cmd == "same" || cmd == "complement") && a.size() == 3) {
    const auto x = load(a[1]);
    const auto y = load(a[2]);
    if (!x || !y) return 2;
    return compare(*x, *y, cmd == "complement");
  }
  if (cmd == "levels" && a.size() == 3) {
    const auto x = load(a[1]);
    return x ? levels(*x, std::atoi(a[2].c_str())) : 2;
  }
  if (cmd == "size" && a.size() == 4) {
    const auto x = load(a[1]);
    if (!x) return 2;
    const int w = std::atoi(a[2].c_str()), h = std::atoi(a[3].c_str());
    if (x->width == w && x->height == h) return 0;
    std::cerr << "check_tool: " << a[1] << " is " << x->width << "x" << x->height << ", not " << w
              << "x" << h << "\n";
    return 1;
  }
  if ((cmd == "truncate" || cmd == "corrupt") && a.size() == 4) {
    std::optional<std::string> bytes = readBytes(a[1]);
    if (!bytes) return 2;
    const std::size_t k = std::size_t(std::strtoull(a[3].c_str(), nullptr, 10));
    if (k >= bytes->size()) {
      std::cerr << "check_tool: '" << a[1] << "' has only " << bytes->size() << " bytes\n";
      return 2;
    }
    if (cmd == "truncate") {
      bytes->resize(bytes->size() - k);
    } else {
      (*bytes)[k] = char(~static_cast<unsigned char>((*bytes)[k]));
    }
    return writeBytes(a[2], *bytes);
  }
  if (cmd == "meta" && a.size() == 4) return meta(a[1], a[2], a[3]);
  if (cmd == "ndc" && a.size() == 4)
    return ndc(a[1], std::atoi(a[2].c_str()), std::atoi(a[3].c_str()));
  return usage();
}
