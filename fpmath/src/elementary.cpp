// sin, cos, tan, atan2, log and pow in double-double arithmetic, rounded once (see fpmath.h).
//
// Sources: the series are Taylor's; the reductions are the classical ones (J.-M. Muller,
// "Elementary Functions: Algorithms and Implementation", 3rd ed., 2016: chapter 11 for the
// additive reduction by pi/2 in several parts, Cody and Waite's method; the halving identity
// atan x = 2 atan(x / (1 + sqrt(1 + x^2))); log m = 2 atanh((m - 1) / (m + 1)); exp by
// k ln 2 + r). The constants are pi/2, pi and ln 2 split into doubles, each the nearest of the
// exact value's remainder.
#include "fpmath/fpmath.h"

#include <cmath>
#include <limits>

#include "double_double.h"

namespace fpmath {

namespace {

constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr double INF = std::numeric_limits<double>::infinity();

// pi/2 in six parts: the first five of 26 bits, so k times each is exact for |k| < 2^27.
constexpr double PIO2_PARTS[6] = {0x1.921fb58p+0,  -0x1.dde974p-27,   0x1.1a62630p-54,
                                  0x1.8a2e038p-81, -0x1.f1976b8p-110, 0x1.27044533e63a0p-142};
constexpr DD PI = {0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53};
constexpr DD PIO2 = {0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54};
constexpr DD LN2 = {0x1.62e42fefa39efp-1, 0x1.abc9e3b39803fp-56};

// 1 / k for the series, in double-double, made once.
struct Reciprocals {
  DD of[64];
  Reciprocals() {
    for (int k = 1; k < 64; ++k) of[k] = div(DD{1.0, 0.0}, DD{double(k), 0.0});
  }
};
const DD& inverse(int k) {
  static const Reciprocals table;
  return table.of[k];
}

// The sum of the series term_0 * (1 + q c_1 (1 + q c_2 (...))) is evaluated from its last term;
// these are the plain forward sums, with enough terms for 2^-110 at the reduced arguments.

// sin r and cos r for |r| <= pi/4 (plus a little).
void sinCosReduced(DD r, DD& s, DD& c) {
  const DD r2 = mul(r, r);
  DD term = r;  // r^(2k+1) / (2k+1)!
  s = r;
  for (int k = 1; k < 14; ++k) {
    term = neg(mul(mul(mul(term, r2), inverse(2 * k)), inverse(2 * k + 1)));
    s = add(s, term);
  }
  term = DD{1.0, 0.0};  // r^(2k) / (2k)!
  c = term;
  for (int k = 1; k < 14; ++k) {
    term = neg(mul(mul(mul(term, r2), inverse(2 * k - 1)), inverse(2 * k)));
    c = add(c, term);
  }
}

// x = k pi/2 + r; returns k mod 4 and r.
int reduce(double x, DD& r) {
  // Beyond 2^30 the parts are no longer exact: fold x into one turn first, the same on every
  // platform (fmod is exact), though no longer correctly rounded.
  if (std::fabs(x) > 0x1p30) x = std::fmod(x, 0x1.921fb54442d18p+2);
  const double k = std::nearbyint(x * 0x1.45f306dc9c883p-1);  // x * 2/pi
  r = DD{x, 0.0};
  for (const double part : PIO2_PARTS) r = add(r, neg(twoProd(k, part)));
  const double m = std::fmod(k, 4.0);
  return int(m < 0.0 ? m + 4.0 : m);
}

// atan t for 0 <= t <= 1: three halvings bring t below tan(pi/32), then the series.
DD atanReduced(DD t) {
  const DD one{1.0, 0.0};
  for (int i = 0; i < 3; ++i) t = div(t, add(sqrt(add(mul(t, t), one)), one));
  const DD t2 = mul(t, t);
  DD power = t, sum = t;
  for (int k = 1; k < 20; ++k) {
    power = neg(mul(power, t2));
    sum = add(sum, mul(power, inverse(2 * k + 1)));
  }
  return mul(sum, 8.0);
}

// log x for finite x > 0.
DD logPositive(double x) {
  int e = 0;
  double m = std::frexp(x, &e);    // x = m 2^e, m in [0.5, 1)
  if (m < 0x1.6a09e667f3bcdp-1) {  // below sqrt(1/2): m in [sqrt(1/2), sqrt(2))
    m *= 2.0;
    --e;
  }
  const DD s = div(DD{m - 1.0, 0.0}, twoSum(m, 1.0));  // m - 1 is exact here
  const DD s2 = mul(s, s);
  DD power = s, sum = s;
  for (int k = 1; k < 24; ++k) {
    power = mul(power, s2);
    sum = add(sum, mul(power, inverse(2 * k + 1)));
  }
  return add(mul(sum, 2.0), mul(LN2, double(e)));
}

// exp t for |t.hi| below about 709.8: t = k ln 2 + r, |r| <= ln 2 / 2, exp r by its series.
double expOf(DD t) {
  const double k = std::nearbyint(t.hi / LN2.hi);
  const DD r = add(t, neg(mul(LN2, k)));
  DD term{1.0, 0.0}, sum{1.0, 0.0};
  for (int n = 1; n < 27; ++n) {
    term = mul(mul(term, r), inverse(n));
    sum = add(sum, term);
  }
  return std::ldexp(sum.hi, int(k));
}

bool isOddInteger(double y) { return std::fmod(y, 2.0) == 1.0 || std::fmod(y, 2.0) == -1.0; }

}  // namespace

double sin(double x) {
  if (!std::isfinite(x)) return NaN;
  if (x == 0.0) return x;  // keeps the sign of zero
  DD r, s, c;
  const int q = reduce(x, r);
  sinCosReduced(r, s, c);
  switch (q) {
    case 0: return s.hi;
    case 1: return c.hi;
    case 2: return -s.hi;
    default: return -c.hi;
  }
}

double cos(double x) {
  if (!std::isfinite(x)) return NaN;
  DD r, s, c;
  const int q = reduce(x, r);
  sinCosReduced(r, s, c);
  switch (q) {
    case 0: return c.hi;
    case 1: return -s.hi;
    case 2: return -c.hi;
    default: return s.hi;
  }
}

double tan(double x) {
  if (!std::isfinite(x)) return NaN;
  if (x == 0.0) return x;
  DD r, s, c;
  const int q = reduce(x, r);
  sinCosReduced(r, s, c);
  return (q % 2 == 0 ? div(s, c) : neg(div(c, s))).hi;
}

double atan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return NaN;
  const bool left = std::signbit(x);
  double a = 0.0;
  if (y == 0.0) {
    a = left ? PI.hi : 0.0;
  } else if (x == 0.0) {
    a = PIO2.hi;
  } else if (std::isinf(x) || std::isinf(y)) {
    // Both infinite: the diagonals; x alone: 0 or pi; y alone: pi/2.
    const double quarter = 0x1.921fb54442d18p-1;
    if (std::isinf(x) && std::isinf(y))
      a = left ? 3.0 * quarter : quarter;
    else if (std::isinf(x))
      a = left ? PI.hi : 0.0;
    else
      a = PIO2.hi;
  } else {
    const double ax = std::fabs(x), ay = std::fabs(y);
    const bool steep = ay > ax;
    DD t = steep ? div(DD{ax, 0.0}, DD{ay, 0.0}) : div(DD{ay, 0.0}, DD{ax, 0.0});
    DD angle = atanReduced(t);
    if (steep) angle = add(PIO2, neg(angle));
    if (left) angle = add(PI, neg(angle));
    a = angle.hi;
  }
  return std::signbit(y) ? -a : a;
}

double log(double x) {
  if (std::isnan(x) || x < 0.0) return NaN;
  if (x == 0.0) return -INF;
  if (std::isinf(x)) return INF;
  if (x == 1.0) return 0.0;
  return logPositive(x).hi;
}

double pow(double x, double y) {
  // The special cases of C's pow (C17 F.10.4.4), then exp(y log |x|).
  if (y == 0.0 || x == 1.0) return 1.0;
  if (std::isnan(x) || std::isnan(y)) return NaN;
  const bool integer = std::floor(y) == y;
  const bool negative = std::signbit(x) && integer && isOddInteger(y);
  const double ax = std::fabs(x);
  if (std::isinf(y)) {
    if (ax == 1.0) return 1.0;
    return (ax > 1.0) == (y > 0.0) ? INF : 0.0;
  }
  if (x == 0.0 || std::isinf(x)) {
    const bool large = (x == 0.0) == (y < 0.0);
    const double m = large ? INF : 0.0;
    return negative ? -m : m;
  }
  if (x < 0.0 && !integer) return NaN;
  const DD t = mul(logPositive(ax), y);
  double m = 0.0;
  if (t.hi > 709.8)
    m = INF;
  else if (t.hi < -745.2)
    m = 0.0;
  else
    m = expOf(t);
  return negative ? -m : m;
}

}  // namespace fpmath
