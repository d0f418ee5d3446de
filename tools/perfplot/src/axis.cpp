// Axis ranges and ticks (see axis.h). Tick values are kept as integers times a power of ten (or
// of two), so the labels are exact and the same on every machine.
#include "perfplot/axis.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace perfplot {

namespace {

constexpr int MANTISSAS[3] = {1, 2, 5};

double pow10(int e) { return e >= 0 ? std::pow(10.0, e) : 1.0 / std::pow(10.0, -e); }

// n x 10^e as a double: dividing by an exact power of ten rounds once, multiplying by an inexact
// one would round twice.
double valueOf(long long n, int e) {
  return e >= 0 ? double(n) * pow10(e) : double(n) / std::pow(10.0, -e);
}

// The largest e with 10^e <= v (v > 0), without trusting log10 at exact powers.
int floorLog10(double v) {
  int e = int(std::floor(std::log10(v)));
  while (pow10(e + 1) <= v) ++e;
  while (pow10(e) > v) --e;
  return e;
}

// The 1-2-5 sequence by index: 3e + {0, 1, 2} is {1, 2, 5} x 10^e.
int floorDiv3(int i) { return i >= 0 ? i / 3 : -((-i + 2) / 3); }
int sequenceMantissa(int index) { return MANTISSAS[index - 3 * floorDiv3(index)]; }
double sequenceValue(int index) { return valueOf(sequenceMantissa(index), floorDiv3(index)); }

// The index of the largest sequence value <= v.
int sequenceFloor(double v) {
  const int e = floorLog10(v);
  int index = 3 * e + 2;
  while (sequenceValue(index) > v) --index;
  return index;
}

Axis linearAxis(double lo, double hi, int maxTicks) {
  if (lo == hi) {
    if (lo == 0.0) {
      hi = 1.0;
    } else {
      const double half = std::abs(lo) * 0.5;
      lo -= half;
      hi += half;
    }
  }
  const double raw = hi / double(maxTicks - 1) - lo / double(maxTicks - 1);
  int e = floorLog10(raw);
  const double f = raw / pow10(e);
  int mi = f <= 1.0 ? 0 : f <= 2.0 ? 1 : f <= 5.0 ? 2 : 3;
  if (mi == 3) {
    mi = 0;
    ++e;
  }
  long long kLo = 0, kHi = 0;
  while (true) {
    const double step = valueOf(MANTISSAS[mi], e);
    // A tolerance of 1e-9 steps keeps a value that is a multiple of the step in floating point
    // (0.3 / 0.1 = 2.9999999999999996) from adding a tick beyond it.
    kLo = (long long)std::floor(lo / step + 1e-9);
    kHi = (long long)std::ceil(hi / step - 1e-9);
    if (kHi - kLo + 1 <= maxTicks) break;
    if (++mi == 3) {
      mi = 0;
      ++e;
    }
  }
  Axis axis;
  axis.scale = AxisScale::Linear;
  axis.style = TickStyle::Linear;
  const int decimals = e < 0 ? -e : 0;
  for (long long k = kLo; k <= kHi; ++k) {
    const long long n = k * MANTISSAS[mi];
    axis.ticks.push_back(Tick{valueOf(n, e), decimalText(n, e, decimals)});
  }
  axis.lo = axis.ticks.front().value;
  axis.hi = axis.ticks.back().value;
  return axis;
}

std::string powerOfTwoText(int k) {
  if (k < -4 || k > 19) return "2^" + std::to_string(k);
  // 2^-k = 5^k x 10^-k, exactly.
  if (k >= 0) return decimalText(1LL << k, 0);
  long long five = 1;
  for (int i = 0; i < -k; ++i) five *= 5;
  return decimalText(five, k);
}

int strideFor(int span, int maxTicks) {
  int stride = 1;
  while (span / stride + 1 > maxTicks) ++stride;
  return stride;
}

Axis logAxis(double lo, double hi, std::span<const double> values, int maxTicks) {
  Axis axis;
  axis.scale = AxisScale::Log;
  const bool powersOfTwo = std::all_of(values.begin(), values.end(), [](double v) {
    int exponent = 0;
    return std::frexp(v, &exponent) == 0.5;
  });
  if (powersOfTwo) {
    int kLo = 0, kHi = 0;
    std::frexp(lo, &kLo);
    std::frexp(hi, &kHi);
    --kLo;
    --kHi;
    if (kLo == kHi) {
      --kLo;
      ++kHi;
    }
    axis.style = TickStyle::PowersOfTwo;
    axis.lo = std::ldexp(1.0, kLo);
    axis.hi = std::ldexp(1.0, kHi);
    const int stride = strideFor(kHi - kLo, maxTicks);
    for (int k = kLo; k <= kHi; k += stride)
      axis.ticks.push_back(Tick{std::ldexp(1.0, k), powerOfTwoText(k)});
    return axis;
  }
  int iLo = sequenceFloor(lo), iHi = sequenceFloor(hi);
  if (sequenceValue(iHi) < hi) ++iHi;
  if (iLo == iHi) {
    --iLo;
    ++iHi;
  }
  if (iHi - iLo + 1 <= maxTicks) {
    axis.style = TickStyle::OneTwoFive;
    axis.lo = sequenceValue(iLo);
    axis.hi = sequenceValue(iHi);
    for (int i = iLo; i <= iHi; ++i) {
      axis.ticks.push_back(Tick{sequenceValue(i), decimalText(sequenceMantissa(i), floorDiv3(i))});
    }
    return axis;
  }
  int dLo = floorLog10(lo), dHi = floorLog10(hi);
  if (pow10(dHi) < hi) ++dHi;
  if (dLo == dHi) {
    --dLo;
    ++dHi;
  }
  axis.style = TickStyle::Decades;
  axis.lo = pow10(dLo);
  axis.hi = pow10(dHi);
  const int stride = strideFor(dHi - dLo, maxTicks);
  for (int d = dLo; d <= dHi; d += stride) axis.ticks.push_back(Tick{pow10(d), decimalText(1, d)});
  return axis;
}

}  // namespace

double Axis::fraction(double v) const {
  if (scale == AxisScale::Log) return (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo));
  return (v - lo) / (hi - lo);
}

Axis makeAxis(std::span<const double> values, AxisScale scale, int maxTicks, bool includeZero) {
  maxTicks = std::max(maxTicks, 2);
  double lo = values.empty() ? 0.0 : values[0], hi = lo;
  for (double v : values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (scale == AxisScale::Log) {
    if (values.empty()) lo = hi = 1.0;
    return logAxis(lo, hi, values, maxTicks);
  }
  if (includeZero) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
  }
  return linearAxis(lo, hi, maxTicks);
}

std::string decimalText(long long n, int e, int decimals) {
  if (n == 0) return decimals > 0 ? "0." + std::string(std::size_t(decimals), '0') : "0";
  const std::string sign = n < 0 ? "-" : "";
  unsigned long long m = n < 0 ? 0ULL - (unsigned long long)n : (unsigned long long)n;
  while (m % 10 == 0) {
    m /= 10;
    ++e;
  }
  const std::string digits = std::to_string(m);
  const int lead = e + int(digits.size()) - 1;  // the power of ten of the leading digit
  if (lead >= 7 || lead < -4) {
    std::string text = sign + digits.substr(0, 1);
    if (digits.size() > 1) text += "." + digits.substr(1);
    return text + "E" + std::to_string(lead);
  }
  std::string whole, fraction;
  if (e >= 0) {
    whole = digits + std::string(std::size_t(e), '0');
  } else {
    const int point = int(digits.size()) + e;  // digits before the decimal point
    whole = point > 0 ? digits.substr(0, std::size_t(point)) : "0";
    fraction = point > 0 ? digits.substr(std::size_t(point))
                         : std::string(std::size_t(-point), '0') + digits;
  }
  if (decimals >= 0 && int(fraction.size()) < decimals)
    fraction += std::string(std::size_t(decimals) - fraction.size(), '0');
  return sign + whole + (fraction.empty() ? "" : "." + fraction);
}

}  // namespace perfplot
