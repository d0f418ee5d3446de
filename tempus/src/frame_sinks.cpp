#include "tempus/frame_sinks.h"

#include <cstring>
#include <limits>

#include "tempus/encode8.h"
#include "tempus/shading.h"

namespace tempus {

void ImageSink::beginFrame(const Scene& scene, const std::vector<BoxPlace>&) {
  m_width = scene.width;
  m_height = scene.height;
  m_rgb.assign(std::size_t(m_width) * std::size_t(m_height) * 3, 0);
}

void ImageSink::deliver(const BoxPlace& place, const BufferBox& box) {
  for (int y = place.rect.y0; y < place.rect.y1; ++y) {
    for (int x = place.rect.x0; x < place.rect.x1; ++x) {
      const Vec3& I = box.intensity[box.index(x, y)];
      std::uint8_t* px =
          m_rgb.data() + (std::size_t(y) * std::size_t(m_width) + std::size_t(x)) * 3;
      px[0] = encode8(I.r);
      px[1] = encode8(I.g);
      px[2] = encode8(I.b);
    }
  }
}

const RecordChannel* RecordsSink::find(const std::string& name) const {
  for (const RecordChannel& c : m_channels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::vector<std::pair<std::string, bool>> recordChannels(const Scene& scene) {
  std::vector<std::pair<std::string, bool>> out;
  for (const char* name : {"Z", "P.x", "P.y", "P.z", "N.x", "N.y", "N.z", "object", "face"}) {
    out.push_back({name, false});
  }
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    out.push_back({"light" + std::to_string(l) + ".dl", false});
    out.push_back({"light" + std::to_string(l) + ".n", false});
  }
  if (scene.fusion == Fusion::Union) {
    for (std::size_t l = 0; l < scene.lights.size(); ++l) {
      const int words = (scene.lights[l].n() + 31) / 32;
      for (int k = 0; k < words; ++k)
        out.push_back({"light" + std::to_string(l) + ".set" + std::to_string(k), true});
    }
  }
  return out;
}

void cellRecordValues(const Scene& scene, const BufferBox& box, std::size_t i,
                      std::vector<LightReach>& reach, std::uint32_t* out) {
  const auto put = [&](std::size_t c, float v) { std::memcpy(out + c, &v, 4); };
  const bool covered = box.object[i] >= 0;
  put(0, covered ? float(1.0 / box.w[i]) : std::numeric_limits<float>::infinity());
  for (int k = 0; k < 3; ++k) {
    put(std::size_t(1 + k), float(box.P[i][k]));
    put(std::size_t(4 + k), float(box.N[i][k]));
  }
  put(7, float(box.object[i]));
  put(8, float(box.face[i]));
  cellReach(box, scene, i, reach);
  const std::size_t lights = scene.lights.size();
  std::size_t c = 9 + 2 * lights;
  for (std::size_t l = 0; l < lights; ++l) {
    // dl = n - (the point sources reaching the cell): the darkness level, or with transparent
    // casters attenuating, n minus the sum of the transmissions.
    put(9 + 2 * l, float(double(scene.lights[l].n()) - reach[l].litPoints));
    put(10 + 2 * l, float(scene.lights[l].n()));
  }
  if (scene.fusion != Fusion::Union) return;
  for (std::size_t l = 0; l < lights; ++l) {
    const int words = (scene.lights[l].n() + 31) / 32;
    const bool has = !box.unionSets.empty();
    for (int k = 0; k < words; ++k) out[c++] = has ? box.blockedWord(int(l), i, k) : 0u;
  }
}

void RecordsSink::beginFrame(const Scene& scene, const std::vector<BoxPlace>&) {
  m_scene = &scene;
  m_width = scene.width;
  m_height = scene.height;
  const std::size_t n = std::size_t(m_width) * std::size_t(m_height);
  m_channels.clear();
  for (const auto& [name, isUint] : recordChannels(scene)) {
    RecordChannel c;
    c.name = name;
    c.isUint = isUint;
    if (isUint) {
      c.uints.assign(n, 0u);
    } else {
      c.floats.assign(n, 0.0f);
    }
    m_channels.push_back(std::move(c));
  }
  m_values.assign(m_channels.size(), 0u);
}

void RecordsSink::deliver(const BoxPlace& place, const BufferBox& box) {
  for (int y = place.rect.y0; y < place.rect.y1; ++y) {
    for (int x = place.rect.x0; x < place.rect.x1; ++x) {
      const std::size_t o = std::size_t(y) * std::size_t(m_width) + std::size_t(x);
      cellRecordValues(*m_scene, box, box.index(x, y), m_reach, m_values.data());
      for (std::size_t c = 0; c < m_channels.size(); ++c) {
        RecordChannel& ch = m_channels[c];
        if (ch.isUint) {
          ch.uints[o] = m_values[c];
        } else {
          std::memcpy(&ch.floats[o], &m_values[c], 4);
        }
      }
    }
  }
}

}  // namespace tempus
