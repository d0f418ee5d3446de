#pragma once
// Sinks that gather a whole frame in memory: the 8-bit image coded by encode8 (the path that
// bypasses the device), and the cell records as the channels `--records` writes. Neither touches
// a file; the program hands what they gathered to the image-I/O module.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tempus/box_sink.h"
#include "tempus/shading.h"

namespace tempus {

// RGB, 8 bits per channel, row 0 at the top.
class ImageSink : public BoxSink {
 public:
  void beginFrame(const Scene& scene, const std::vector<BoxPlace>& order) override;
  void deliver(const BoxPlace& place, const BufferBox& box) override;

  int width() const { return m_width; }
  int height() const { return m_height; }
  const std::vector<std::uint8_t>& rgb() const { return m_rgb; }

 private:
  int m_width = 0, m_height = 0;
  std::vector<std::uint8_t> m_rgb;
};

// One channel of the records file: FLOAT or UINT values, row 0 = image row 0.
struct RecordChannel {
  std::string name;
  bool isUint = false;
  std::vector<float> floats;
  std::vector<std::uint32_t> uints;
};

// The records' channels for a scene, in file order: name and whether UINT (else FLOAT).
std::vector<std::pair<std::string, bool>> recordChannels(const Scene& scene);

// The records of one cell as 32-bit values in channel order (FLOAT channels as their bits), into
// out[0 .. recordChannels(scene).size()). `reach` is scratch space.
void cellRecordValues(const Scene& scene, const BufferBox& box, std::size_t cell,
                      std::vector<LightReach>& reach, std::uint32_t* out);

// The frame's records with exactly the channels docs/renderer.md lists ("Records and the
// inspector"): Z, P.x, P.y, P.z, N.x, N.y, N.z, object, face (background: object -1, Z infinite),
// light<i>.dl and light<i>.n per light, and under the union fusion light<i>.set<k> (32 point
// sources' blocked bits each, point 32k + b in bit b).
class RecordsSink : public BoxSink {
 public:
  void beginFrame(const Scene& scene, const std::vector<BoxPlace>& order) override;
  void deliver(const BoxPlace& place, const BufferBox& box) override;

  int width() const { return m_width; }
  int height() const { return m_height; }
  const std::vector<RecordChannel>& channels() const { return m_channels; }
  const RecordChannel* find(const std::string& name) const;

 private:
  const Scene* m_scene = nullptr;
  int m_width = 0, m_height = 0;
  std::vector<RecordChannel> m_channels;
  std::vector<LightReach> m_reach;
  std::vector<std::uint32_t> m_values;
};

}  // namespace tempus
