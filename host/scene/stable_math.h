#pragma once
// sin and cos from + - * / only, so procedural geometry is bit-identical on every machine
// (libm's sin/cos may differ in the last ulp between implementations). Accurate to about 1e-15
// on any argument of magnitude below 1e6, which is all the generator needs.
namespace fg::scene {

struct SinCos {
    double sin, cos;
};

SinCos stable_sincos(double x);

} // namespace fg::scene
