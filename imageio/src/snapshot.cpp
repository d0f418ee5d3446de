// Numbered snapshots (see snapshot.h).
#include <imageio/snapshot.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace imageio {

std::string nextSnapshotPath(const std::string& stem) {
  for (int n = 1; n <= 999; ++n) {
    char number[8];
    std::snprintf(number, sizeof number, "%03d", n);
    const std::string path = stem + "-" + number + ".png";
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return path;
  }
  return "";
}

std::string writeSnapshot(const std::string& stem, int width, int height,
                          const std::vector<std::uint8_t>& rgb) {
  const std::string path = nextSnapshotPath(stem);
  if (path.empty())
    return "snapshot: error: " + stem + "-001.png to " + stem + "-999.png all exist";
  Image image;
  image.width = width;
  image.height = height;
  image.channels = 3;
  image.pixels = rgb;
  std::string error;
  if (!writeImage(path, image, error)) return "snapshot: error: " + error;
  return "snapshot: wrote " + path + " (" + std::to_string(width) + " x " + std::to_string(height) +
         ")";
}

}  // namespace imageio
