#pragma once
// Four doubles side by side, for the cell loops that do the same arithmetic on neighbouring cells.
//
// The type is the GCC/Clang vector extension, so the one source builds natively (AVX2 under the
// project's -march) and for the browser page's wasm32 target (where the compiler carries each
// lane out one by one). Every operation used here is an IEEE operation on each lane alone:
// +, -, *, / and the square root are correctly rounded, so a lane gives the same bits as the
// scalar expression it replaces, evaluated in the same order; -ffp-contract=off keeps a * b + c
// two roundings in a lane as in a scalar. Nothing here reorders a sum or fuses an operation.
#include <cmath>
#include <cstdint>

namespace tempus::lanes {

inline constexpr int WIDTH = 4;

typedef double F64x4 __attribute__((vector_size(4 * sizeof(double))));
typedef std::int64_t I64x4 __attribute__((vector_size(4 * sizeof(std::int64_t))));

inline F64x4 splat(double v) { return F64x4{v, v, v, v}; }

// Lane by lane: mask ? a : b, the mask all ones or all zeros per lane (as comparisons give).
inline F64x4 select(I64x4 mask, F64x4 a, F64x4 b) {
  return (F64x4)(((I64x4)a & mask) | ((I64x4)b & ~mask));
}

// The correctly rounded square root of each lane: the same bits as std::sqrt of the lane.
inline F64x4 sqrt(F64x4 v) {
#if defined(__AVX__)
  return __builtin_ia32_sqrtpd256(v);
#else
  return F64x4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}

// Three channels of four cells: x[k], y[k], z[k] are the channels of lane k.
struct Vec3x4 {
  F64x4 x, y, z;
};

// glm::dot's order: (a.x b.x + a.y b.y) + a.z b.z.
inline F64x4 dot(const Vec3x4& a, const Vec3x4& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }

}  // namespace tempus::lanes
