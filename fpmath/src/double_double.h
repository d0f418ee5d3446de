#pragma once
// Double-double numbers: an unevaluated sum hi + lo of two doubles with |lo| <= ulp(hi) / 2, about
// 104 bits. Built from exact two-sum and two-product (Dekker's splitting, so no fused
// multiply-add is needed and every platform computes the same bits). Sources: T. J. Dekker, "A
// floating-point technique for extending the available precision" (Numerische Mathematik 18,
// 1971); D. E. Knuth, TAOCP vol. 2, 4.2.2 (two-sum); Y. Hida, X. S. Li and D. H. Bailey,
// "Library for double-double and quad-double arithmetic" (2007), for the forms of +, *, / used.
namespace fpmath {

struct DD {
  double hi = 0.0;
  double lo = 0.0;
};

DD twoSum(double a, double b);   // a + b exactly
DD twoProd(double a, double b);  // a * b exactly (|a|, |b| < 2^996)
DD add(DD a, DD b);
DD add(DD a, double b);
DD mul(DD a, DD b);
DD mul(DD a, double b);
DD div(DD a, DD b);
DD sqrt(DD a);  // a >= 0
inline DD neg(DD a) { return {-a.hi, -a.lo}; }

}  // namespace fpmath
