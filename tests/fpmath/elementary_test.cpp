// fpmath's functions are the correctly rounded results: checked against GCC's binary128 versions
// (libquadmath, 113 bits, shares no code with fpmath), rounded once to double, over arguments
// spread across the ranges the pipeline uses and far beyond; and C's special cases.
#include <fpmath/fpmath.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <quadmath.h>

#include <gtest/gtest.h>
#include <tempus/random.h>

namespace {

// The arguments come from the point sets' generator, so they are the same on every run.
struct Arguments {
  tempus::SplitMix64 random;
  double uniform() { return random.uniform(); }
};

constexpr int SAMPLES = 100000;

// Counts the samples where fpmath differs from the binary128 result rounded to double.
int misrounded(std::uint64_t seed, const std::function<bool(Arguments&)>& differs) {
  Arguments a{tempus::SplitMix64(seed)};
  int count = 0;
  for (int i = 0; i < SAMPLES; ++i) count += differs(a) ? 1 : 0;
  return count;
}

// An angle of either sign from 1e-8 to 1e6 radians, on a logarithmic scale.
double angle(Arguments& a) {
  const double magnitude = std::ldexp(1.0 + a.uniform(), int(a.uniform() * 47.0) - 27);
  return a.uniform() < 0.5 ? -magnitude : magnitude;
}

TEST(Fpmath, SinCosTanAreCorrectlyRounded) {
  EXPECT_EQ(misrounded(1,
                       [](Arguments& a) {
                         const double x = angle(a);
                         return fpmath::sin(x) != double(sinq(x));
                       }),
            0);
  EXPECT_EQ(misrounded(2,
                       [](Arguments& a) {
                         const double x = angle(a);
                         return fpmath::cos(x) != double(cosq(x));
                       }),
            0);
  EXPECT_EQ(misrounded(3,
                       [](Arguments& a) {
                         const double x = angle(a);
                         return fpmath::tan(x) != double(tanq(x));
                       }),
            0);
}

TEST(Fpmath, SinCosOfDegreesTheScenesWrite) {
  // Every whole degree and half degree from -720 to 720, as a rotation or a field of view makes them.
  for (int h = -1440; h <= 1440; ++h) {
    const double x = double(h) * 0.5 * (3.14159265358979323846 / 180.0);
    ASSERT_EQ(fpmath::sin(x), double(sinq(x))) << h * 0.5 << " degrees";
    ASSERT_EQ(fpmath::cos(x), double(cosq(x))) << h * 0.5 << " degrees";
    if (h % 180 != 0) {
      ASSERT_EQ(fpmath::tan(x), double(tanq(x))) << h * 0.5 << " degrees";
    }
  }
}

TEST(Fpmath, Atan2IsCorrectlyRounded) {
  EXPECT_EQ(misrounded(4,
                       [](Arguments& a) {
                         const double y = (a.uniform() * 2.0 - 1.0) *
                                          std::ldexp(1.0, int(a.uniform() * 80.0) - 40);
                         const double x = a.uniform() * 2.0 - 1.0;
                         return fpmath::atan2(y, x) != double(atan2q(y, x));
                       }),
            0);
}

TEST(Fpmath, LogAndPowAreCorrectlyRounded) {
  EXPECT_EQ(misrounded(5,
                       [](Arguments& a) {
                         const double x =
                             std::ldexp(0.5 + a.uniform(), int(a.uniform() * 2000.0) - 1000);
                         return fpmath::log(x) != double(logq(x));
                       }),
            0);
  // The shading's (R . E)^g and the gamma maps' (i / 255)^(1 / gamma).
  EXPECT_EQ(misrounded(6,
                       [](Arguments& a) {
                         const double x = a.uniform(), y = 1.0 + a.uniform() * 199.0;
                         return fpmath::pow(x, y) != double(powq(x, y));
                       }),
            0);
  EXPECT_EQ(misrounded(7,
                       [](Arguments& a) {
                         const double x = 0.01 + a.uniform() * 100.0,
                                      y = (a.uniform() - 0.5) * 20.0;
                         return fpmath::pow(x, y) != double(powq(x, y));
                       }),
            0);
}

TEST(Fpmath, SpecialCasesAreCs) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::signbit(fpmath::sin(-0.0)));
  EXPECT_EQ(fpmath::cos(0.0), 1.0);
  EXPECT_TRUE(std::isnan(fpmath::sin(inf)));
  EXPECT_EQ(fpmath::atan2(0.0, -1.0), double(acosq(-1)));
  EXPECT_TRUE(std::signbit(fpmath::atan2(-0.0, 1.0)));
  EXPECT_EQ(fpmath::atan2(1.0, 0.0), double(acosq(-1) / 2));
  EXPECT_EQ(fpmath::atan2(-inf, -inf), double(-3 * acosq(-1) / 4));
  EXPECT_EQ(fpmath::log(1.0), 0.0);
  EXPECT_EQ(fpmath::log(0.0), -inf);
  EXPECT_TRUE(std::isnan(fpmath::log(-1.0)));
  EXPECT_EQ(fpmath::pow(0.0, 0.0), 1.0);
  EXPECT_EQ(fpmath::pow(0.0, 20.0), 0.0);
  EXPECT_EQ(fpmath::pow(-2.0, 3.0), -8.0);
  EXPECT_EQ(fpmath::pow(-0.0, -1.0), -inf);
  EXPECT_TRUE(std::isnan(fpmath::pow(-2.0, 0.5)));
  EXPECT_EQ(fpmath::pow(2.0, 2000.0), inf);
  EXPECT_EQ(fpmath::pow(0.5, 2000.0), 0.0);
  EXPECT_EQ(fpmath::pow(0.5, inf), 0.0);
  // Huge angles are folded into one turn: finite, and the same everywhere.
  EXPECT_TRUE(std::isfinite(fpmath::sin(1e300)));
}

}  // namespace
