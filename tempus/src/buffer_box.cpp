#include "tempus/buffer_box.h"

namespace tempus {

void BufferBox::allocate(const PixelRect& r, int lightCount) {
  rect = r;
  lights = lightCount;
  const std::size_t n = cells();
  w.assign(n, 0.0);
  object.assign(n, -1);
  face.assign(n, -1);
  // P, N and the intensity are sized but not cleared: resolveCells writes P and N of every cell
  // and shadeBox its intensity (each of the two before any stage reads them), so a value left
  // from the box's last use is always overwritten first.
  P.resize(n);
  N.resize(n);
  flags.assign(n * std::size_t(lightCount), 0);
  objectLevel.assign(n * std::size_t(lightCount), 0);
  darkness.assign(n * std::size_t(lightCount), 0);
  sfEpoch.assign(n * std::size_t(lightCount), 0);
  sbEpoch.assign(n * std::size_t(lightCount), 0);
  lightEpoch.assign(std::size_t(lightCount), 0);
  epochCounter = 0;
  blockedCells.clear();
  unionSets.clear();
  faceCount.clear();
  intensity.resize(n);
}

void UnionSets::allocate(const std::vector<int>& points, std::size_t cells, bool withTransmission) {
  clear();
  m_cells = cells;
  std::size_t total = 0;
  for (int n : points) {
    const int words = (n + 31) / 32;
    m_words.push_back(words);
    m_bitOffset.push_back(total);
    total += std::size_t(words) * cells;
  }
  m_bits.assign(total, 0u);
  if (!withTransmission) return;
  std::size_t offset = 0;
  for (int n : points) {
    m_transmissionOffset.push_back(offset);
    offset += std::size_t(n) * cells;
  }
  m_transmission.assign(offset, 1.0f);
}

void UnionSets::clear() {
  m_cells = 0;
  m_bits.clear();
  m_words.clear();
  m_bitOffset.clear();
  m_transmission.clear();
  m_transmissionOffset.clear();
}

}  // namespace tempus
