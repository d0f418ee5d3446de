#include "surfsup/colour.h"

#include <algorithm>
#include <cmath>

namespace surfsup {

Rgb Colour::rgb() const { return form == Form::HSV ? hsvToRgb(given.x, given.y, given.z) : given; }

Rgb hsvToRgb(double hueDegrees, double saturation, double value) {
  // The hexcone model: six sectors of 60 degrees.
  double h = std::fmod(hueDegrees, 360.0);
  if (h < 0.0) h += 360.0;
  const double s = std::clamp(saturation, 0.0, 1.0);
  const double v = value;
  const double sector = h / 60.0;
  const int i = std::min(5, int(std::floor(sector)));
  const double f = sector - i;
  const double p = v * (1.0 - s);
  const double q = v * (1.0 - s * f);
  const double t = v * (1.0 - s * (1.0 - f));
  switch (i) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

}  // namespace surfsup
