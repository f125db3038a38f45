// exp, expm1, log, pow and the cube root over a lane type T (kernels/lanes.hpp), for the laws whose fits are
// powers and exponentials (jackson_green, kogut_etsion, the Etsion unloading, the general unloading exponent) and
// for Thornton's elastic recovery and the adhesion effect (cube root).
//
// Which function each path takes is decided here, in lane_exp, lane_expm1, lane_log, lane_pow and PowerBase below,
// and nowhere else: with T = double (one contact: the handle and the scalar batch kernel) they are glibc's std::exp,
// std::expm1, std::log and std::pow, so a handle gives the bits it gave before these laws ran on vectors and a stored
// state continues bit for bit (tests/checkpoint). With T = a SIMD vector (the vector batch kernel) they are the
// polynomials below, written once over T: Highway's hwy/contrib/math (1.0.3) Exp, Expm1 and Log (after Cephes and
// musl's log): a Cody–Waite reduction by ln 2 and a degree-12 polynomial for exp, the reduction to [√2/2, √2) and an
// odd series in z = (y−1)/(y+1) for log. They use only + − × ÷, truncation and exact bit operations, each rounded
// once (no FMA: EPC_KERNEL_OPTIONS has -ffp-contract=off and the polynomials are written as separate products and
// sums), so SSE4, AVX2 and AVX-512 give the same bits as each other; against glibc they differ by a few ulp
// (tests/core/test_lane_math.cpp calls them on double: log and exp within 4 · 2⁻⁵³ relative, pow within 1e-14 over
// the laws' bases and exponents).
//
// Why not libm on the vector path, SLEEF or Highway's own functions (measured on this project's 2-core AVX2/AVX-512
// machine, Debian 12, glibc 2.36, GCC 12, 65,536 arguments per run, the fastest of 15 runs, ns per value on AVX2,
// pow(x, y) for x in [1, 1e5] and the exponents of the laws, relative error against long double powl):
//   - glibc's pow: 8.9 ns, 1.1e-16 — but one lane at a time;
//   - SLEEF 3.5's Sleef_powd4_u10avx2: 9.0 ns (no faster than glibc on four lanes), 1.1e-16; Debian ships it as a
//     shared library only, a run-time dependency the library otherwise does not have;
//   - Highway's Exp(y·Log(x)): 3.5 ns, at most 1.9e-15 — but its polynomials use MulAdd, an FMA on AVX2 and
//     AVX-512 and a product and a sum on SSE4, so each instruction set would give other bits.
// And why not these polynomials on the handle too: on one contact they were slower than glibc's (the scalar
// batch, one contact at a time: jackson_green 148.5 -> 206.5 ns, kogut_etsion 54.6 -> 92.8 ns per contact), and
// they moved stored results of these laws by an ulp (tests/checkpoint).
//
// The bound between the paths (docs/architecture.md, tests/support/vector_bound.hpp): for the laws that take these
// functions the vector batch gives the handle's force within 1e-14 relative; every other law, and Thornton and
// adhesion (the cube root below is glibc's algorithm on every lane, with libm's bits), stay bit for bit. The force
// is compared on the contact's force scale (the largest |F| along its path), not on |F| alone: near the opening
// point the unloading force F_m s^n, s = (δ − δ_res)/(δ_m − δ_res), tends to zero, and an error ε in δ_res (a few
// ulp of δ_m, from the exp and log of the unloading shape) changes it by about n F_m s^{n−1} δ_m ε/(δ_m − δ_res):
// a relative error in |F| without bound as s → 0 but one of order ε on F_m, the scale the contact's dynamics sees.
// The stiffness and the contact radius, ∝ s^{n−1} and √s, are more sensitive there (s^{n−2}, s^{−1/2}): their
// bounds are looser, stated and measured with the force's in docs/architecture.md.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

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

// glibc's cbrt (sysdeps/ieee754/dbl-64/s_cbrt.c): the polynomial first guess of ∛m for the mantissa m in [0.5, 1),
// in its evaluation order, and ∛2, ∛4 for the exponent's remainder; one place for the scalar and the lane-generic
// cube root below.
template <class T>
inline T cbrt_seed(T m) {
    return 0.354895765043919860 +
           ((1.50819193781584896 +
             ((-2.11499494167371287 +
               ((2.44693122563534430 + ((-1.83469277483613086 + (0.784932344976639262 - 0.145263899385486377 * m) * m) * m)) *
                m)) *
              m)) *
            m);
}
inline constexpr double cbrt_2 = 1.2599210498948731648, cbrt_square_2 = 1.5874010519681994748;

// The cube root of a finite x > 0 with the bits of glibc's cbrt: its algorithm (frexp, the polynomial above, the
// Halley step in glibc's order, ldexp), with frexp and ldexp done on the exponent bits. One contact (T = double)
// takes this overload: inlined because libm's cbrt, with its frexp, ldexp and scalbn calls, was half of an elastic
// JKR step's instructions (callgrind); its bits are libm's (tests/core/test_adhesion_cbrt.cpp), so a stored contact
// (adhesion, Thornton's elastic recovery) continues exactly as before. Every argument the laws and effects give is
// positive and finite: radii, Γ and E* are bounded (docs/bad_input.md).
inline double cube_root(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    int xe = 0;
    if ((bits >> 52) == 0) {
        const double scaled = x * 18014398509481984.0;
        std::memcpy(&bits, &scaled, sizeof bits);
        xe = -54;
    }
    xe += static_cast<int>(bits >> 52) - 1022;
    bits = (bits & 0x000fffffffffffffULL) | (1022ULL << 52);
    double xm;
    std::memcpy(&xm, &bits, sizeof xm);
    const double u = cbrt_seed(xm);
    const double t2 = u * u * u;
    constexpr double factor[5] = {1.0 / cbrt_square_2, 1.0 / cbrt_2, 1.0, cbrt_2, cbrt_square_2};
    const double ym = u * (t2 + 2.0 * xm) / (2.0 * t2 + xm) * factor[2 + xe % 3];
    std::memcpy(&bits, &ym, sizeof bits);
    bits += static_cast<std::uint64_t>(static_cast<std::int64_t>(xe / 3)) << 52;
    double r;
    std::memcpy(&r, &bits, sizeof r);
    return r;
}

// The same steps on a vector of contacts (the vector batch kernel): the exponent arithmetic on doubles (|xe| < 2¹¹:
// exact), xe / 3 truncated as C's integer division, its remainder picking the factor, and ldexp as a product by an
// exact power of two (the result ∛x is never subnormal). The same bits as the overload above on every lane
// (tests/stress/test_vector_batch.cpp: Thornton and adhesion bit for bit on every instruction set).
template <class T>
T cube_root(T x) {
    const mask_t<T> subnormal = x < 2.2250738585072014e-308;
    T xe;
    const T xm = frexp_normal(choose(subnormal, x * 18014398509481984.0, x), xe);  // 2^54
    xe = choose(subnormal, xe - 54.0, xe);
    const T u = cbrt_seed(xm);
    const T t2 = u * u * u;
    // glibc's factor[2 + xe % 3] and ldexp(·, xe / 3), with C's division towards zero.
    const T third = truncate(xe / 3.0);
    const T rest = xe - 3.0 * third;
    const T factor = choose(rest == 0.0, T(1.0),
                            choose(rest == 1.0, T(cbrt_2),
                                   choose(rest == 2.0, T(cbrt_square_2),
                                          choose(rest == -1.0, T(1.0 / cbrt_2), T(1.0 / cbrt_square_2)))));
    const T ym = u * (t2 + 2.0 * xm) / (2.0 * t2 + xm) * factor;
    return ym * exp2_integer(third);
}

// What the laws call: glibc's function for one contact, the polynomial above for a vector (see the top of this
// file). The one place where the two paths part.
template <class T>
inline constexpr bool is_one_contact = std::is_same_v<T, double>;

template <class T>
T lane_exp(T x) {
    if constexpr (is_one_contact<T>) return std::exp(x);
    else return exponential(x);
}
template <class T>
T lane_expm1(T x) {
    if constexpr (is_one_contact<T>) return std::expm1(x);
    else return exponential_minus_one(x);
}
template <class T>
T lane_log(T x) {
    if constexpr (is_one_contact<T>) return std::log(x);
    else return logarithm(x);
}
// x^y for x > 0 (y a double, or one exponent per lane).
template <class T, class Y>
T lane_pow(T x, Y y) {
    if constexpr (is_one_contact<T>) return std::pow(x, y);
    else return power(x, y);
}

// A base x > 0 of which several powers are taken: one contact keeps x and takes std::pow(x, y) for each, as the
// laws did before; a vector keeps ln x, computed once, and takes e^{y ln x} for each.
template <class T>
struct PowerBase {
    T value;  // x for one contact, ln x for a vector
};
template <class T>
PowerBase<T> power_base(T x) {
    if constexpr (is_one_contact<T>) return {x};
    else return {logarithm(x)};
}
// The base x/c, for a constant c > 0 with ln c = log_c.
template <class T>
PowerBase<T> divided(const PowerBase<T>& b, double c, double log_c) {
    if constexpr (is_one_contact<T>) return {b.value / c};
    else return {b.value - log_c};
}
template <class T>
PowerBase<T> choose(mask_t<T> mask, const PowerBase<T>& a, const PowerBase<T>& b) {
    return {choose(mask, a.value, b.value)};
}
template <class T>
T power_of(const PowerBase<T>& b, double y) {
    if constexpr (is_one_contact<T>) return std::pow(b.value, y);
    else return exponential(b.value * y);
}

}  // namespace epcontact
