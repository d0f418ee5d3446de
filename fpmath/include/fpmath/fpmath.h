#pragma once
// The elementary functions of the pipeline, the same bits on every platform.
//
// The C libraries round these functions differently in the last bit: glibc (the programs) and
// musl (emscripten's, in the browser page) disagree on about 3% of sines, cosines and tangents,
// 18% of arc tangents and a few in ten thousand logarithms and powers. A last-bit difference in a
// rotation or in the camera's focal length moves every vertex, so the page would not make the
// programs' picture. These functions are evaluated in double-double arithmetic (about 104 bits)
// with only IEEE additions, multiplications, divisions and square roots, which every platform
// rounds alike (and -ffp-contract=off keeps them unfused), then rounded once to a double: the
// correctly rounded result, except when the exact value lies within about 2^-100 of a halfway
// point between two doubles. glibc's results are correctly rounded in all but about 0.1% of
// arguments, so the pictures the programs made with glibc are unchanged (docs/architecture.md,
// "The browser page").
//
// sin, cos and tan reduce their argument by a six-part pi/2, exact for |x| < 2^27 * pi/2 (about
// 2.1e8); beyond that the result is still the same on every platform but no longer correctly
// rounded. pow's subnormal results (below 2^-1022) may be one unit off in the last place.
namespace fpmath {

double sin(double x);
double cos(double x);
double tan(double x);
double atan2(double y, double x);
double log(double x);
double pow(double x, double y);

}  // namespace fpmath
