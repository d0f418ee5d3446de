#pragma once
// An axis: its range and its labelled ticks, linear or logarithmic.
//
// Linear axes step by 1, 2 or 5 times a power of ten and end on a tick ("nice numbers"). A
// logarithmic axis chooses by its values: powers of two when every value is one (benchmark
// arguments usually are), and its range is then exactly the values' range; otherwise the 1-2-5
// sequence (1, 2, 5, 10, 20, ...) when that many ticks fit, else powers of ten, every k-th one
// when there are too many. Labels are exact decimals from integers, never printed doubles, and
// use E notation (2.5E7) from 10^7 up and below 10^-4, "2^K" for powers of two beyond 2^19 or
// below 2^-4 (the device's characters are digits, upper-case letters and punctuation).
#include <span>
#include <string>
#include <vector>

namespace perfplot {

enum class AxisScale { Linear, Log };
enum class TickStyle { Linear, PowersOfTwo, OneTwoFive, Decades };

struct Tick {
  double value = 0.0;
  std::string label;
};

struct Axis {
  AxisScale scale = AxisScale::Linear;
  TickStyle style = TickStyle::Linear;
  double lo = 0.0;  // the axis' ends, in data units (lo < hi)
  double hi = 1.0;
  std::vector<Tick> ticks;  // increasing, within [lo, hi]

  // Where `v` lies along the axis: 0 at lo, 1 at hi (in log space for a log axis).
  double fraction(double v) const;
};

// The axis for finite `values` (not empty; all positive for a log axis) with at most `maxTicks`
// labelled ticks (at least 2). `includeZero` stretches a linear axis to take in 0.
Axis makeAxis(std::span<const double> values, AxisScale scale, int maxTicks,
              bool includeZero = false);

// The exact text of n x 10^e: "1024", "0.25", "-3.5", "2.5E7", "1E-5". With `decimals` >= 0 a
// plain number is written with exactly that many digits after the point ("1.50").
std::string decimalText(long long n, int e, int decimals = -1);

}  // namespace perfplot
