// teaching_check: what the teaching program tests need beside the programs. Images are compared
// by their decoded pixels.
//
//   teaching_check arrival DIR W H BOX ORDER   DIR/frame-NNNN.png: one per box of a W x H frame in
//       BOX x BOX boxes; frame k differs from frame k - 1 (frame -1: black) only inside the k-th box
//       of ORDER (rows, bottom-up, serpentine, columns, centre-out, computed here on its own), and
//       somewhere inside it
//   teaching_check gif FILE W H N    FILE is a GIF89a of W x H with at least N frames, looping
//   teaching_check overlay A B BOX   A is B with white drawn on it: every pixel that differs is white
//       in A, and every pixel on a box's outline is white in A
//   teaching_check whiteonly A B     every pixel where A and B differ is white in A, and some do
//   teaching_check regions V R N     V's colours follow R's light0.dl and object channels: one
//       colour each for background, lit (dl 0), penumbra and umbra (dl N), all four different
//   teaching_check levels V R CH     V's colour is a one-to-one function of R's channel CH where
//       R's object is not -1
//   teaching_check corner SHOT A     A equals the bottom-left A-sized corner of SHOT (a window's
//       screenshot of the whole device frame, whose bottom-left is device (0, 0))
//   teaching_check within A B X0 Y0 X1 Y1   A and B differ only inside the rectangle (x0 <= x < x1,
//       y0 <= y < y1, rows from the top), and somewhere inside it
//   teaching_check outside A B X0 Y0 X1 Y1  A and B are the same inside the rectangle, and differ
//       somewhere outside it
//
// Exit codes: 0 the check holds, 1 it does not (what differs is printed), 2 usage or a file that
// cannot be read.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <imageio/image_io.h>

namespace {

struct Rect {
  int x0, y0, x1, y1;
};

std::optional<imageio::Image> load(const std::string& path) {
  std::string error;
  auto image = imageio::readImage(path, error);
  if (!image) std::cerr << "teaching_check: " << error << "\n";
  return image;
}

using Rgb = std::tuple<int, int, int>;
Rgb pixel(const imageio::Image& im, int x, int y) {
  const std::uint8_t* p = im.row(y) + std::size_t(x) * std::size_t(im.channels);
  return {p[0], p[1], p[2]};
}
bool white(const imageio::Image& im, int x, int y) { return pixel(im, x, y) == Rgb{255, 255, 255}; }

// The boxes in arrival order, as the renderer's documentation defines each order.
std::vector<Rect> boxOrder(int w, int h, int b, const std::string& order) {
  const int across = (w + b - 1) / b, down = (h + b - 1) / b;
  const auto at = [&](int bx, int by) {
    return Rect{bx * b, by * b, std::min((bx + 1) * b, w), std::min((by + 1) * b, h)};
  };
  std::vector<Rect> out;
  if (order == "rows" || order == "centre-out") {
    for (int by = 0; by < down; ++by)
      for (int bx = 0; bx < across; ++bx) out.push_back(at(bx, by));
    if (order == "centre-out") {
      const auto d = [&](const Rect& r) {
        const double x = 0.5 * (r.x0 + r.x1) - 0.5 * w, y = 0.5 * (r.y0 + r.y1) - 0.5 * h;
        return x * x + y * y;
      };
      std::stable_sort(out.begin(), out.end(),
                       [&](const Rect& p, const Rect& q) { return d(p) < d(q); });
    }
  } else if (order == "bottom-up") {
    for (int by = down - 1; by >= 0; --by)
      for (int bx = 0; bx < across; ++bx) out.push_back(at(bx, by));
  } else if (order == "serpentine") {
    for (int by = 0; by < down; ++by)
      for (int k = 0; k < across; ++k) out.push_back(at(by % 2 ? across - 1 - k : k, by));
  } else if (order == "columns") {
    for (int bx = 0; bx < across; ++bx)
      for (int by = 0; by < down; ++by) out.push_back(at(bx, by));
  }
  return out;
}

int arrival(const std::string& dir, int w, int h, int b, const std::string& order) {
  const std::vector<Rect> boxes = boxOrder(w, h, b, order);
  if (boxes.empty()) {
    std::cerr << "teaching_check: unknown order '" << order << "'\n";
    return 2;
  }
  imageio::Image previous{
      w, h, 3, std::vector<std::uint8_t>(std::size_t(w) * std::size_t(h) * 3, 0), {}};
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame-%04zu.png", k);
    auto frame = load(dir + name);
    if (!frame) return 1;
    if (frame->width != w || frame->height != h) {
      std::cerr << "teaching_check: " << name << " is " << frame->width << "x" << frame->height
                << "\n";
      return 1;
    }
    const Rect& r = boxes[k];
    std::size_t inside = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (pixel(*frame, x, y) == pixel(previous, x, y)) continue;
        if (x < r.x0 || x >= r.x1 || y < r.y0 || y >= r.y1) {
          std::cerr << "teaching_check: frame " << k << " differs from frame " << int(k) - 1
                    << " at (" << x << ", " << y << "), outside its box " << r.x0 << ".."
                    << r.x1 - 1 << " x " << r.y0 << ".." << r.y1 - 1 << "\n";
          return 1;
        }
        ++inside;
      }
    }
    if (inside == 0) {
      std::cerr << "teaching_check: frame " << k << " is the same as the frame before it\n";
      return 1;
    }
    previous = std::move(*frame);
  }
  char extra[32];
  std::snprintf(extra, sizeof extra, "/frame-%04zu.png", boxes.size());
  if (std::ifstream(dir + extra)) {
    std::cerr << "teaching_check: more frames than the " << boxes.size() << " boxes\n";
    return 1;
  }
  std::cout << boxes.size() << " frames, each changing only its own box\n";
  return 0;
}

// Counts a GIF's image descriptors by walking its blocks (GIF89a: header, screen descriptor,
// global colour table, then extensions and images until the trailer).
int gif(const std::string& path, int w, int h, int n) {
  std::ifstream in(path, std::ios::binary);
  const std::string d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto u16 = [&](std::size_t i) {
    return int(std::uint8_t(d[i])) | (int(std::uint8_t(d[i + 1])) << 8);
  };
  if (d.size() < 13 || d.compare(0, 6, "GIF89a") != 0) {
    std::cerr << "teaching_check: '" << path << "' is not a GIF89a file\n";
    return 1;
  }
  if (u16(6) != w || u16(8) != h) {
    std::cerr << "teaching_check: the GIF is " << u16(6) << "x" << u16(8) << "\n";
    return 1;
  }
  std::size_t i = 13;
  const unsigned flags = std::uint8_t(d[10]);
  if (flags & 0x80) i += 3u << ((flags & 7) + 1);
  int frames = 0;
  bool loops = false;
  const auto skipSubBlocks = [&]() {
    while (i < d.size() && d[i] != 0) i += 1 + std::uint8_t(d[i]);
    ++i;
  };
  while (i < d.size()) {
    const unsigned char tag = std::uint8_t(d[i]);
    if (tag == 0x3B) break;
    if (tag == 0x21) {
      if (i + 14 < d.size() && std::uint8_t(d[i + 1]) == 0xFF &&
          d.compare(i + 3, 8, "NETSCAPE") == 0)
        loops = true;
      i += 2;
      skipSubBlocks();
    } else if (tag == 0x2C) {
      ++frames;
      const unsigned local = std::uint8_t(d[i + 9]);
      i += 10;
      if (local & 0x80) i += 3u << ((local & 7) + 1);
      ++i;  // the LZW minimum code size
      skipSubBlocks();
    } else {
      std::cerr << "teaching_check: a GIF block 0x" << std::hex << unsigned(tag) << " at byte "
                << std::dec << i << "\n";
      return 1;
    }
  }
  std::cout << frames << " frames" << (loops ? ", looping" : "") << "\n";
  return frames >= n && loops ? 0 : 1;
}

int overlay(const imageio::Image& a, const imageio::Image& b, int box) {
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const bool edge = x % box == 0 || y % box == 0 || x % box == box - 1 || y % box == box - 1 ||
                        x == a.width - 1 || y == a.height - 1;
      if (edge && !white(a, x, y)) {
        std::cerr << "teaching_check: (" << x << ", " << y
                  << ") lies on a box outline and is not white\n";
        return 1;
      }
      if (pixel(a, x, y) != pixel(b, x, y) && !white(a, x, y)) {
        std::cerr << "teaching_check: (" << x << ", " << y << ") differs and is not white\n";
        return 1;
      }
    }
  }
  return 0;
}

int whiteOnly(const imageio::Image& a, const imageio::Image& b) {
  std::size_t differ = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (pixel(a, x, y) == pixel(b, x, y)) continue;
      ++differ;
      if (!white(a, x, y)) {
        std::cerr << "teaching_check: (" << x << ", " << y << ") differs and is not white\n";
        return 1;
      }
    }
  }
  std::cout << differ << " pixels drawn\n";
  return differ > 0 ? 0 : 1;
}

int within(const imageio::Image& a, const imageio::Image& b, Rect r) {
  std::size_t inside = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (pixel(a, x, y) == pixel(b, x, y)) continue;
      if (x < r.x0 || x >= r.x1 || y < r.y0 || y >= r.y1) {
        std::cerr << "teaching_check: (" << x << ", " << y << ") differs outside the rectangle\n";
        return 1;
      }
      ++inside;
    }
  }
  std::cout << inside << " pixels differ inside\n";
  return inside > 0 ? 0 : 1;
}

int outside(const imageio::Image& a, const imageio::Image& b, Rect r) {
  std::size_t out = 0;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (pixel(a, x, y) == pixel(b, x, y)) continue;
      if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) {
        std::cerr << "teaching_check: (" << x << ", " << y << ") differs inside the rectangle\n";
        return 1;
      }
      ++out;
    }
  }
  std::cout << out << " pixels differ outside\n";
  return out > 0 ? 0 : 1;
}

const imageio::Channel* channel(const imageio::ChannelImage& r, const std::string& name) {
  const imageio::Channel* c = r.find(name);
  if (!c) std::cerr << "teaching_check: no channel '" << name << "' in the records\n";
  return c;
}

int regions(const imageio::Image& v, const imageio::ChannelImage& r, int n) {
  const imageio::Channel* object = channel(r, "object");
  const imageio::Channel* dl = channel(r, "light0.dl");
  if (!object || !dl) return 2;
  std::map<int, Rgb> colour;  // 0 background, 1 lit, 2 penumbra, 3 umbra
  for (int y = 0; y < v.height; ++y) {
    for (int x = 0; x < v.width; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(v.width) + std::size_t(x);
      const int d = int(dl->floats[i]);
      const int region = object->floats[i] < 0 ? 0 : d == 0 ? 1 : d == n ? 3 : 2;
      const auto [it, added] = colour.insert({region, pixel(v, x, y)});
      if (!added && it->second != pixel(v, x, y)) {
        std::cerr << "teaching_check: region " << region << " has two colours, one at (" << x
                  << ", " << y << ")\n";
        return 1;
      }
    }
  }
  for (const auto& [region, c] : colour) {
    for (const auto& [other, d] : colour) {
      if (region != other && c == d) {
        std::cerr << "teaching_check: regions " << region << " and " << other
                  << " share a colour\n";
        return 1;
      }
    }
  }
  std::cout << colour.size() << " regions\n";
  return colour.size() == 4 ? 0 : 1;
}

int levels(const imageio::Image& v, const imageio::ChannelImage& r, const std::string& name) {
  const imageio::Channel* object = channel(r, "object");
  const imageio::Channel* level = channel(r, name);
  if (!object || !level) return 2;
  std::map<float, Rgb> colour;
  std::map<Rgb, float> back;
  for (int y = 0; y < v.height; ++y) {
    for (int x = 0; x < v.width; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(v.width) + std::size_t(x);
      if (object->floats[i] < 0) continue;
      const Rgb c = pixel(v, x, y);
      const auto [it, added] = colour.insert({level->floats[i], c});
      const auto [jt, backAdded] = back.insert({c, level->floats[i]});
      if ((!added && it->second != c) || (!backAdded && jt->second != level->floats[i])) {
        std::cerr << "teaching_check: the colour at (" << x << ", " << y
                  << ") is not one-to-one with " << name << "\n";
        return 1;
      }
    }
  }
  std::cout << colour.size() << " levels\n";
  return colour.size() >= 2 ? 0 : 1;
}

int corner(const imageio::Image& shot, const imageio::Image& a) {
  if (a.width > shot.width || a.height > shot.height) {
    std::cerr << "teaching_check: the image is larger than the screenshot\n";
    return 1;
  }
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      if (pixel(a, x, y) != pixel(shot, x, shot.height - a.height + y)) {
        std::cerr << "teaching_check: the screenshot differs at image pixel (" << x << ", " << y
                  << ")\n";
        return 1;
      }
    }
  }
  return 0;
}

int usage() {
  std::cerr
      << "usage: teaching_check arrival DIR W H BOX ORDER | gif FILE W H N | overlay A B BOX | "
         "whiteonly A B | regions V R N | levels V R CHANNEL | corner SHOT A | within A B X0 Y0 X1 "
         "Y1 | outside A B X0 Y0 X1 Y1\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  if (a.empty()) return usage();
  const auto num = [&](std::size_t k) { return std::atoi(a[k].c_str()); };
  if (a[0] == "arrival" && a.size() == 6) return arrival(a[1], num(2), num(3), num(4), a[5]);
  if (a[0] == "gif" && a.size() == 5) return gif(a[1], num(2), num(3), num(4));
  if ((a[0] == "overlay" && a.size() == 4) || (a[0] == "whiteonly" && a.size() == 3)) {
    const auto x = load(a[1]), y = load(a[2]);
    if (!x || !y) return 2;
    if (x->width != y->width || x->height != y->height) {
      std::cerr << "teaching_check: the images differ in size\n";
      return 1;
    }
    return a[0] == "overlay" ? overlay(*x, *y, num(3)) : whiteOnly(*x, *y);
  }
  if ((a[0] == "within" || a[0] == "outside") && a.size() == 7) {
    const auto x = load(a[1]), y = load(a[2]);
    if (!x || !y || x->width != y->width || x->height != y->height) return 2;
    const Rect r{num(3), num(4), num(5), num(6)};
    return a[0] == "within" ? within(*x, *y, r) : outside(*x, *y, r);
  }
  if (a[0] == "corner" && a.size() == 3) {
    const auto x = load(a[1]), y = load(a[2]);
    return x && y ? corner(*x, *y) : 2;
  }
  if ((a[0] == "regions" || a[0] == "levels") && a.size() == 4) {
    const auto v = load(a[1]);
    std::string error;
    const auto r = imageio::readExr(a[2], error);
    if (!v || !r) {
      if (!r) std::cerr << "teaching_check: " << error << "\n";
      return 2;
    }
    return a[0] == "regions" ? regions(*v, *r, num(3)) : levels(*v, *r, a[3]);
  }
  return usage();
}
