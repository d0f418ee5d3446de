#pragma once
// The one place an intensity becomes an 8-bit code (docs/renderer.md, "Screen conventions":
// Colour). The box
// writer and the file sink that bypasses the device both call it; no other code converts.
#include <cmath>
#include <cstdint>

namespace tempus {

// Clamps to [0, 1] and codes as lrint(255 x): rounding to the nearest integer, halves to even
// (the default rounding mode). std::nearbyint rounds the same way and compiles to one instruction,
// where lrint is a library call. NaN codes as 0.
inline std::uint8_t encode8(double x) {
  if (!(x > 0.0)) return 0;
  if (x >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::nearbyint(255.0 * x));
}

}  // namespace tempus
