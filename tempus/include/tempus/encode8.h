#pragma once
// The one place an intensity becomes an 8-bit code (docs/renderer.md, "Screen conventions":
// Colour). The box writer and the file sink that bypasses the device (a row at a time, with
// encode8Row) both call it; no other code converts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "tempus/lanes.h"

namespace tempus {

// Clamps to [0, 1] and codes as lrint(255 x): rounding to the nearest integer, halves to even
// (the default rounding mode). std::nearbyint rounds the same way and compiles to one instruction,
// where lrint is a library call. NaN codes as 0.
inline std::uint8_t encode8(double x) {
  if (!(x > 0.0)) return 0;
  if (x >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::nearbyint(255.0 * x));
}

// encode8 of n values side by side: out[k] = encode8(in[k]), four values at a time by the same
// operations (a comparison with 0 and with 1, 255 x rounded to the nearest, halves to even), so
// the same code for every value, NaN included.
inline void encode8Row(const double* in, std::uint8_t* out, std::size_t n) {
  using namespace lanes;
  std::size_t k = 0;
  for (; k + WIDTH <= n; k += WIDTH) {
    F64x4 x;
    std::memcpy(&x, in + k, sizeof x);
#if defined(__AVX__)
    const F64x4 rounded = __builtin_ia32_roundpd256(splat(255.0) * x, 0x0C);  // nearbyint
#else
    const F64x4 s = splat(255.0) * x;
    const F64x4 rounded{std::nearbyint(s[0]), std::nearbyint(s[1]), std::nearbyint(s[2]),
                        std::nearbyint(s[3])};
#endif
    // 0 unless x > 0 (NaN too), 255 where x >= 1, else the rounded code, an integer in [0, 255].
    const F64x4 code = select((I64x4)(x > splat(0.0)),
                              select((I64x4)(x >= splat(1.0)), splat(255.0), rounded), splat(0.0));
    typedef std::int32_t I32x4 __attribute__((vector_size(4 * sizeof(std::int32_t))));
    typedef std::uint8_t U8x4 __attribute__((vector_size(4)));
    const U8x4 bytes = __builtin_convertvector(__builtin_convertvector(code, I32x4), U8x4);
    std::memcpy(out + k, &bytes, sizeof bytes);
  }
  for (; k < n; ++k) out[k] = encode8(in[k]);
}

}  // namespace tempus
