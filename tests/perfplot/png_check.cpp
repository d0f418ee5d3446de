// png_check: what the perfplot program tests ask of its images, by decoded pixels.
//
//   png_check size FILE W H                 FILE is W x H
//   png_check colour FILE R G B MIN [MAX]   FILE has MIN to MAX pixels of exactly (R, G, B)
//   png_check same A B                      A and B have the same size and pixels
//
// Exit codes: 0 the check holds, 1 it does not (what was found is printed), 2 usage or a file
// that cannot be read.
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <imageio/image_io.h>

namespace {

std::optional<imageio::Image> load(const std::string& path) {
  std::string error;
  std::optional<imageio::Image> image = imageio::readImage(path, error);
  if (!image) std::cerr << "png_check: " << error << "\n";
  return image;
}

bool number(const std::string& text, long& out) {
  char* end = nullptr;
  out = std::strtol(text.c_str(), &end, 10);
  return !text.empty() && *end == '\0';
}

int usage() {
  std::cerr << "usage: png_check size FILE W H | colour FILE R G B MIN [MAX] | same A B\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  if (a.empty()) return usage();
  if (a[0] == "size" && a.size() == 4) {
    long w = 0, h = 0;
    if (!number(a[2], w) || !number(a[3], h)) return usage();
    const std::optional<imageio::Image> image = load(a[1]);
    if (!image) return 2;
    if (image->width == w && image->height == h && image->channels == 3) return 0;
    std::cerr << "png_check: " << a[1] << " is " << image->width << "x" << image->height << "x"
              << image->channels << ", expected " << w << "x" << h << "x3\n";
    return 1;
  }
  if (a[0] == "colour" && (a.size() == 6 || a.size() == 7)) {
    long rgb[3] = {0, 0, 0}, least = 0, most = -1;
    for (int c = 0; c < 3; ++c) {
      if (!number(a[std::size_t(2 + c)], rgb[c])) return usage();
    }
    if (!number(a[5], least) || (a.size() == 7 && !number(a[6], most))) return usage();
    const std::optional<imageio::Image> image = load(a[1]);
    if (!image || image->channels < 3) return 2;
    long count = 0;
    for (std::size_t i = 0; i + 2 < image->pixels.size(); i += std::size_t(image->channels)) {
      if (image->pixels[i] == rgb[0] && image->pixels[i + 1] == rgb[1] &&
          image->pixels[i + 2] == rgb[2])
        ++count;
    }
    std::cout << count << " pixels of (" << rgb[0] << ", " << rgb[1] << ", " << rgb[2] << ")\n";
    if (count >= least && (most < 0 || count <= most)) return 0;
    std::cerr << "png_check: " << count << " pixels of (" << rgb[0] << ", " << rgb[1] << ", "
              << rgb[2] << "), expected " << least
              << (most < 0 ? " or more" : " to " + std::to_string(most)) << "\n";
    return 1;
  }
  if (a[0] == "same" && a.size() == 3) {
    const std::optional<imageio::Image> x = load(a[1]), y = load(a[2]);
    if (!x || !y) return 2;
    if (x->width == y->width && x->height == y->height && x->channels == y->channels &&
        x->pixels == y->pixels)
      return 0;
    std::cerr << "png_check: " << a[1] << " and " << a[2] << " differ\n";
    return 1;
  }
  return usage();
}
