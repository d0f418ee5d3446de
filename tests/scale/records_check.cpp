// records_check FILE.exr W H LIGHTS: the records file of a W x H frame has exactly the channels
// docs/renderer.md lists for LIGHTS lights, the background has object -1 and an infinite Z, and
// every covered cell a finite positive Z and a unit normal. Exit 0 when it holds, 1 when not, 2 on
// usage or an unreadable file.
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include <imageio/image_io.h>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: records_check FILE.exr W H LIGHTS\n");
    return 2;
  }
  std::string error;
  const auto img = imageio::readExr(argv[1], error);
  if (!img) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 2;
  }
  const int w = std::atoi(argv[2]), h = std::atoi(argv[3]), lights = std::atoi(argv[4]);
  std::set<std::string> want{"Z", "P.x", "P.y", "P.z", "N.x", "N.y", "N.z", "object", "face"};
  for (int l = 0; l < lights; ++l) {
    want.insert("light" + std::to_string(l) + ".dl");
    want.insert("light" + std::to_string(l) + ".n");
  }
  std::set<std::string> got;
  for (const auto& c : img->channels) got.insert(c.name);
  if (got != want || img->width != w || img->height != h) {
    std::fprintf(stderr, "channels or size differ: %dx%d, %zu channels\n", img->width, img->height,
                 got.size());
    return 1;
  }
  const auto& Z = img->find("Z")->floats;
  const auto& obj = img->find("object")->floats;
  const auto &nx = img->find("N.x")->floats, &ny = img->find("N.y")->floats,
             &nz = img->find("N.z")->floats;
  int covered = 0, background = 0;
  for (std::size_t i = 0; i < Z.size(); ++i) {
    if (obj[i] < 0) {
      ++background;
      if (!std::isinf(Z[i])) return std::fprintf(stderr, "background Z is finite at %zu\n", i), 1;
      continue;
    }
    ++covered;
    const double len =
        std::sqrt(double(nx[i]) * nx[i] + double(ny[i]) * ny[i] + double(nz[i]) * nz[i]);
    if (!(Z[i] > 0) || !std::isfinite(Z[i]) || std::abs(len - 1.0) > 1e-5) {
      return std::fprintf(stderr, "bad record at %zu\n", i), 1;
    }
  }
  std::printf("%d covered cells, %d background\n", covered, background);
  return covered > 0 && background > 0 ? 0 : 1;
}
