// exp, expm1, log and pow over a lane type T (kernels/lanes.hpp), for the laws whose fits are powers and
// exponentials (jackson_green, kogut_etsion, the Etsion unloading, the general unloading exponent): written once,
// run on one contact (T = double: the handle and the scalar batch) and on a vector of contacts (the vector batch
// kernel), with the same bits. The algorithms and coefficients are Highway's hwy/contrib/math (1.0.3) Exp, Expm1
// and Log (after Cephes and musl's log): a Cody–Waite reduction by ln 2 and a degree-12 polynomial for exp, the
// reduction to [√2/2, √2) and an odd series in z = (y−1)/(y+1) for log. Only + − × ÷, truncation and exact bit
// operations are used, each rounded once (no FMA: EPC_KERNEL_OPTIONS has -ffp-contract=off and the polynomials are
// written as separate products and sums), so every instruction set gives the bits of the scalar code.
//
// Why not libm, SLEEF or Highway's own functions (measured on this project's 2-core AVX2/AVX-512 machine,
// Debian 12, glibc 2.36, GCC 12, 65,536 arguments per run, the fastest of 15 runs, ns per value on AVX2, pow(x, y)
// for x in [1, 1e5] and the exponents of the laws, relative error against long double powl):
//   - glibc's pow: 8.9 ns, 1.1e-16 — but one lane at a time;
//   - SLEEF 3.5's Sleef_powd4_u10avx2: 9.0 ns (no faster than glibc on four lanes), 1.1e-16; Debian ships it as a
//     shared library only, a run-time dependency the library otherwise does not have;
//   - Highway's Exp(y·Log(x)): 3.5 ns, at most 1.9e-15 — but its polynomials use MulAdd, an FMA on AVX2 and
//     AVX-512 and a product and a sum on SSE4, so each instruction set gives other bits, and none gives libm's.
// The vector path must give the residual overlap δ_res of the handle path to the bit: near the opening point the
// unloading force F_m s^n, s = (δ − δ_res)/(δ_m − δ_res), has a relative error of about δ_res ε/(δ − δ_res) for an
// error ε in δ_res, so no relative bound between two paths holds there unless δ_res is the same. Highway's
// algorithms without FMA, used by both paths, give the same bits everywhere at Highway's speed less the fused
// products; measured against glibc (tests/core/test_lane_math.cpp): log within 2 ulp, exp and pow within the
// bounds stated there.
#pragma once

#include "epcontact/core/kernels/lanes.hpp"

namespace epcontact {

// e^x. Exact reduction x = q ln 2 + r, |r| ≤ ln 2/2 (q ln2_hi is exact for |q| < 2^20: fdlibm's split of ln 2),
// e^r − 1 ≈ r + r² P(r), and the result scaled by 2^q in two exact factors (so results down to the subnormal range
// and up to overflow come out right). Below −1000 the result is 0, as Highway's; NaN gives NaN.
template <class T>
T exp_minus_one_reduced(T r) {
    // Highway's ExpPoly coefficients (Taylor's 1/n! corrected for the interval).
    T p(2.08860621107283687536341e-9);
    p = p * r + 2.51112930892876518610661e-8;
    p = p * r + 2.75573911234900471893338e-7;
    p = p * r + 2.75572362911928827629423e-6;
    p = p * r + 2.4801587159235472998791e-5;
    p = p * r + 0.000198412698960509205564975;
    p = p * r + 0.00138888888889774492207962;
    p = p * r + 0.00833333333331652721664984;
    p = p * r + 0.0416666666666665047591422;
    p = p * r + 0.166666666666666851703837;
    p = p * r + 0.5;
    return p * (r * r) + r;
}

template <class T>
struct ExpReduction {
    T q, r;
};

template <class T>
ExpReduction<T> exp_reduce(T x) {
    constexpr double inverse_ln2 = 1.442695040888963407359924681;
    constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
    T q = truncate(x * inverse_ln2 + choose(x < 0.0, T(-0.5), T(0.5)));
    q = choose(q > 2000.0, T(2000.0), choose(q < -2000.0, T(-2000.0), q));  // keeps the scale's bits defined
    q = choose(q == q, q, T(0.0));                                             // NaN: r stays NaN
    return {q, (x - q * ln2_hi) - q * ln2_lo};
}

// y · 2^q for integral |q| ≤ 2000, in two factors that are each a normal power of two.
template <class T>
T scale_by_power_of_two(T y, T q) {
    const T half = truncate(q * 0.5);
    return (y * exp2_integer(half)) * exp2_integer(q - half);
}

template <class T>
T exponential(T x) {
    const ExpReduction<T> e = exp_reduce(x);
    const T y = scale_by_power_of_two(exp_minus_one_reduced(e.r) + 1.0, e.q);
    return choose(x < -1000.0, T(0.0), y);
}

// e^x − 1, accurate also for small |x| (Highway's Expm1: the polynomial alone below ln 2/2, where q = 0).
template <class T>
T exponential_minus_one(T x) {
    const ExpReduction<T> e = exp_reduce(x);
    const T y = exp_minus_one_reduced(e.r);
    const T z = choose(absolute(x) < 0.346573590279972654708616, y, scale_by_power_of_two(y + 1.0, e.q) - 1.0);
    return choose(x < -1000.0, T(-1.0), z);
}

// ln x for positive normal x (the laws' arguments: ratios of overlaps and fitted powers, far from 0 and ∞).
template <class T>
T logarithm(T x) {
    constexpr double ln2_hi = 0.693147180369123816490, ln2_lo = 1.90821492927058770002e-10;
    T k;
    const T y = log_reduce(x, k);
    const T f = y - 1.0;
    const T z = f / (y + 1.0);
    const T z2 = z * z, z4 = z2 * z2;
    // Highway's LogPoly: the series of 2 atanh(z) − 2z, split into even and odd powers of z².
    const T even = ((T(0.1479819860511658591) * z4 + 0.1818357216161805012) * z4 + 0.2857142874366239149) * z4 +
                   0.6666666666666735130;
    const T odd = ((T(0.1531383769920937332) * z4 + 0.2222219843214978396) * z4 + 0.3999999999940941908) * z4;
    const T series = even * z2 + odd;
    return k * ln2_hi - ((z * (f - series) - k * ln2_lo) - f);
}

// x^y from ln x: e^{y ln x}. Several powers of one base share its logarithm.
template <class T, class Y>
T power_from_log(T log_x, Y y) {
    return exponential(log_x * y);
}

template <class T, class Y>
T power(T x, Y y) {
    return power_from_log(logarithm(x), y);
}

// The cube root of a finite x > 0 with the bits of glibc's cbrt: its algorithm (sysdeps/ieee754/dbl-64/s_cbrt.c:
// frexp, the same polynomial and Halley step in the same order, ldexp), with frexp and ldexp done on the exponent
// bits (tests/core/test_adhesion_cbrt.cpp checks the bits against libm's). Lane-generic, so thornton's unloading
// (and the adhesion effect) take it on one contact and on a vector of contacts alike, with libm's bits.
template <class T>
T cube_root(T x) {
    const mask_t<T> subnormal = x < 2.2250738585072014e-308;
    T xe;
    const T xm = frexp_normal(choose(subnormal, x * 18014398509481984.0, x), xe);  // 2^54
    xe = choose(subnormal, xe - 54.0, xe);
    const T u = 0.354895765043919860 +
                ((1.50819193781584896 +
                  ((-2.11499494167371287 +
                    ((2.44693122563534430 +
                      ((-1.83469277483613086 + (0.784932344976639262 - 0.145263899385486377 * xm) * xm) * xm)) *
                     xm)) *
                   xm)) *
                 xm);
    const T t2 = u * u * u;
    constexpr double cbrt2 = 1.2599210498948731648, square_cbrt2 = 1.5874010519681994748;
    // glibc's factor[2 + xe % 3] and ldexp(·, xe / 3), with C's division towards zero.
    const T third = truncate(xe / 3.0);
    const T rest = xe - 3.0 * third;
    const T factor = choose(rest == 0.0, T(1.0),
                            choose(rest == 1.0, T(cbrt2),
                                   choose(rest == 2.0, T(square_cbrt2),
                                          choose(rest == -1.0, T(1.0 / cbrt2), T(1.0 / square_cbrt2)))));
    const T ym = u * (t2 + 2.0 * xm) / (2.0 * t2 + xm) * factor;
    return ym * exp2_integer(third);
}

}  // namespace epcontact
