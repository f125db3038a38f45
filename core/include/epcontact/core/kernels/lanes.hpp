// Lane-generic law code: a law's `update_lanes<T>` is written once over a number type T and compiled twice — with
// T = double (one contact: the handle and the scalar batch kernel) and with T = a SIMD vector of doubles (several
// contacts per instruction: the vector batch kernel, core/src/vector_batch.cpp). What T must provide:
//   + − × ÷ with T and double on either side, comparisons giving mask_t<T>, masks combined with & | !,
//   root(x) (the IEEE square root), absolute(x), finite(x), choose(mask, a, b) (a where mask, else b), any(mask)
//   (whether some lane may hold: lets one contact skip the branches it is not on, which changes no selected value;
//   a vector answers true, every branch computed, as contacts arrive in random branch order), and
//   where_each(mask, f, v...): calls f(double&...) lane by lane, only for the lanes where mask holds (the rare
//   steps that keep a libm function on both paths: rathbone's pow, adhesion's expm1 and log1p — so both builds call
//   the same libm and get the same bits);
//   some(mask) (whether some lane holds, tested for real also on a vector: for branches that few contacts take,
//   such as the blend windows of fit_junction.hpp); truncate(x) (towards zero), and the two exact bit operations
//   the lane-generic exp, log and cube root of kernels/lane_math.hpp need: log_reduce and frexp_normal (exponent
//   and mantissa) and exp2_integer (2^q for an integral q). The exp, log and pow of the fits are glibc's for
//   T = double and those polynomials for a vector (kernels/lane_math.hpp: the paths agree within 1e-14 there).
// Branches become masks: every branch's value is computed and the mask selects. Because + − × ÷ and √ are
// correctly rounded in IEEE arithmetic, and FMA contraction is off in every translation unit that instantiates a
// law (EPC_KERNEL_OPTIONS: -ffp-contract=off), both builds give the same bits for the same inputs wherever the code
// uses only those.
// This header is the T = double half; the vector half lives beside the vector kernel.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "epcontact/core/response.hpp"

namespace epcontact {

// The mask type of T: bool for double, T::Mask for a vector type.
template <class T>
struct MaskOf {
    using type = typename T::Mask;
};
template <>
struct MaskOf<double> {
    using type = bool;
};
template <class T>
using mask_t = typename MaskOf<T>::type;

inline double root(double x) { return std::sqrt(x); }
inline double absolute(double x) { return std::fabs(x); }
inline bool finite(double x) { return std::isfinite(x); }
inline double choose(bool mask, double a, double b) { return mask ? a : b; }
inline bool any(bool mask) { return mask; }
inline bool some(bool mask) { return mask; }
inline double truncate(double x) { return std::trunc(x); }

// x = y · 2^k with y in [√2/2, √2) and k integral, for a positive normal x (kernels/lane_math.hpp's logarithm;
// the bit manipulation of musl's log, as Highway's hwy/contrib/math Log does it). Other inputs give some value,
// never undefined behaviour (the vector half computes it on lanes that are then not selected).
inline double log_reduce(double x, double& k) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const std::uint64_t shifted = bits + 0x00095F6200000000ull;  // + (bits of 1.0 − bits of 0x3FE6A09E00000000)
    // k = (shifted >> 52) − 1023, exactly, through the double 2^52 + (shifted >> 52).
    const std::uint64_t kbits = (shifted >> 52) | 0x4330000000000000ull;
    double kd;
    std::memcpy(&kd, &kbits, sizeof kd);
    k = kd - 4503599627371519.0;  // 2^52 + 1023
    const std::uint64_t ybits = (bits & 0xFFFFFFFFull) | ((shifted & 0x000FFFFF00000000ull) + 0x3FE6A09E00000000ull);
    double y;
    std::memcpy(&y, &ybits, sizeof y);
    return y;
}

// x = m · 2^e with m in [1/2, 1) and e integral, for a positive normal x (frexp's split, on the exponent bits).
inline double frexp_normal(double x, double& e) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const std::uint64_t ebits = (bits >> 52) | 0x4330000000000000ull;
    double ed;
    std::memcpy(&ed, &ebits, sizeof ed);
    e = ed - 4503599627371518.0;  // 2^52 + 1022
    bits = (bits & 0x000FFFFFFFFFFFFFull) | 0x3FE0000000000000ull;
    double m;
    std::memcpy(&m, &bits, sizeof m);
    return m;
}

// 2^q for an integral q in [−1022, 1023] (an exact power of two; other q give some value, never UB): the low bits
// of the double 2^52 + 1023 + q are q + 1023, the biased exponent.
inline double exp2_integer(double q) {
    const double t = q + 4503599627371519.0;
    std::uint64_t bits;
    std::memcpy(&bits, &t, sizeof bits);
    bits <<= 52;
    double r;
    std::memcpy(&r, &bits, sizeof r);
    return r;
}

template <class F, class... V>
void where_each(bool mask, F&& f, V&... values) {
    if (mask) f(values...);
}

// The one-contact updates (a law's update and the composite's) are EPC_SCALAR_INLINE: inlined into their caller
// with everything they call, so the handle pays no call into the law and builds no output it does not return (GCC
// left them out of line, costing Hertz about 18 instructions per call on the handle path, measured with callgrind).
// Only the double instantiation: the vector kernel flattens its own (core/src/vector_batch.cpp); forcing
// update_lanes itself inline there gave wrong AVX2 results with GCC 12 (the handle-against-vector stress tests
// check every instruction set bit for bit). Sanitizer and fuzzing builds (EPC_NO_FLATTEN, kernels/batch.hpp says
// why) leave inlining to the compiler.
#if defined(EPC_NO_FLATTEN)
#define EPC_SCALAR_INLINE inline
#else
#define EPC_SCALAR_INLINE [[gnu::always_inline, gnu::flatten]] inline
#endif

// What update_lanes returns: NormalResponse with the branch as a number (the Branch value), so that it can be a
// lane of T too.
template <class T>
struct LaneResponse {
    T force, stiffness, contact_radius, branch;
};

constexpr double branch_code(Branch b) { return static_cast<double>(static_cast<std::int32_t>(b)); }

inline LaneResponse<double> to_lanes(const NormalResponse& r) {
    return LaneResponse<double>{r.force, r.stiffness, r.contact_radius, branch_code(r.branch)};
}

// std::fmax and std::fmin, lane-generic and inlined, with their results in every case (the larger or smaller; the
// other argument if one is NaN; b when they compare equal, as x86-64's maxsd and minsd, which libm's fmax and fmin
// use): for the generic x86-64 build the compiler calls libm for them.
template <class T>
T larger_of(T a, T b) {
    return choose((a > b) | !(b == b), a, b);
}
template <class T>
T smaller_of(T a, T b) {
    return choose((a < b) | !(b == b), a, b);
}

inline NormalResponse to_response(const LaneResponse<double>& r) {
    return NormalResponse{r.force, r.stiffness, r.contact_radius, static_cast<Branch>(static_cast<std::int32_t>(r.branch))};
}

}  // namespace epcontact
