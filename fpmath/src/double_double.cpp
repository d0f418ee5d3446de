// Double-double arithmetic (see double_double.h).
#include "double_double.h"

#include <cmath>

namespace fpmath {

namespace {

// a + b exactly, when |a| >= |b| or a == 0.
DD quickTwoSum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// a = hi + lo with hi holding the upper 26 bits (Veltkamp's splitting).
void split(double a, double& hi, double& lo) {
  const double t = 134217729.0 * a;  // 2^27 + 1
  hi = t - (t - a);
  lo = a - hi;
}

}  // namespace

DD twoSum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

DD twoProd(double a, double b) {
  const double p = a * b;
  double ah, al, bh, bl;
  split(a, ah, al);
  split(b, bh, bl);
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

DD add(DD a, DD b) {
  DD s = twoSum(a.hi, b.hi);
  const DD t = twoSum(a.lo, b.lo);
  s.lo += t.hi;
  s = quickTwoSum(s.hi, s.lo);
  s.lo += t.lo;
  return quickTwoSum(s.hi, s.lo);
}

DD add(DD a, double b) {
  DD s = twoSum(a.hi, b);
  s.lo += a.lo;
  return quickTwoSum(s.hi, s.lo);
}

DD mul(DD a, DD b) {
  DD p = twoProd(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return quickTwoSum(p.hi, p.lo);
}

DD mul(DD a, double b) {
  DD p = twoProd(a.hi, b);
  p.lo += a.lo * b;
  return quickTwoSum(p.hi, p.lo);
}

DD div(DD a, DD b) {
  // Three quotient digits, each from the remainder left by the ones before.
  const double q1 = a.hi / b.hi;
  DD r = add(a, neg(mul(b, q1)));
  const double q2 = r.hi / b.hi;
  r = add(r, neg(mul(b, q2)));
  const double q3 = r.hi / b.hi;
  return add(quickTwoSum(q1, q2), q3);
}

DD sqrt(DD a) {
  if (!(a.hi > 0.0)) return {0.0, 0.0};
  // One Newton step from the double square root: s + (a - s^2) / (2 s).
  const double s = std::sqrt(a.hi);
  const DD r = add(a, neg(twoProd(s, s)));
  return add(DD{s, 0.0}, r.hi / (2.0 * s));
}

}  // namespace fpmath
