// Joining two published loading fits continuously. Piecewise fits from FEM (Jackson–Green at 1.9 δ_c,
// Kogut–Etsion at 1, 6 and 110 ω_c) do not meet exactly where their authors switch from one to the next: the raw
// force jumps by a few per cent, which a DEM time integrator feels as an impulse and which breaks energy balance.
// A junction replaces the jump by one of two joins, chosen once at law creation from the sign of the jump:
//
//   - the right piece starts ABOVE the left one (upward jump): keep the left piece past the published switch until
//     the two curves cross, and switch there. Both pieces stay exactly as published; only the switch point moves.
//     A smooth blend cannot be used here: climbing the gap makes the curve locally steeper than either piece
//     (F/δ^{3/2} would rise), and an elastic unloading curve of Hertz form would then lie ABOVE the loading curve
//     just below the turning point, so a small unload–reload loop would create energy.
//   - the right piece starts BELOW the left one (downward jump): blend the logarithms of the two pieces with a C¹
//     smoothstep over x ∈ [x_j, x_j e^W], ln f = (1−s) ln f_a + s ln f_b, s = 3t² − 2t³, t = ln(x/x_j)/W.
//     Outside the window both pieces are exactly as published; force and slope are continuous at both ends. The
//     width W = max(ln 1.25, 3 |ln(f_b/f_a)|) keeps d ln f/d ln x ≥ min(slope exponents) − 1/2 > 0 (monotone),
//     given pieces whose log–log slope is ≥ 1 near the junction (true for every fit used here).
// Either way the joined curve never rises faster than its steeper piece, so F/δ^{3/2} stays non-increasing when the
// pieces have it (the property the energy argument of unloading_curve.hpp needs).
//
// Curves are in normalised units: x = δ/δ_ref, f = F/F_ref, with FitValue{f, df/dx}.
#pragma once

#include <cmath>
#include <string>

#include "epcontact/core/error.hpp"
#include "epcontact/core/kernels/lane_math.hpp"
#include "epcontact/core/kernels/lanes.hpp"

namespace epcontact {

// Over a lane type T (kernels/lanes.hpp): one contact (FitValue) or a vector of contacts.
template <class T>
struct BasicFitValue {
    T value = 0.0; // f
    T slope = 0.0; // df/dx
};
using FitValue = BasicFitValue<double>;

template <class T>
BasicFitValue<T> choose(mask_t<T> mask, const BasicFitValue<T>& a, const BasicFitValue<T>& b) {
    return {choose(mask, a.value, b.value), choose(mask, a.slope, b.slope)};
}

// f = c x^p, a power-law fit, from x's PowerBase (kernels/lane_math.hpp: std::pow for one contact; for a vector,
// several fits of one x share its logarithm).
template <class T>
BasicFitValue<T> power_fit(double coefficient, double exponent, T x, const PowerBase<T>& base) {
    const T f = coefficient * power_of(base, exponent);
    return {f, exponent * f / x};
}
inline FitValue power_fit(double coefficient, double exponent, double x) {
    return power_fit(coefficient, exponent, x, power_base(x));
}

struct FitJunction {
    double published = 0.0;  // x_j, where the source switches pieces
    double end = 0.0;        // left piece for x < end (crossing), or the blend window's right end
    double blend_width = 0.0; // W > 0: blend on [published, end]; 0: switch at `end`
    double raw_jump = 0.0;   // f_b(x_j)/f_a(x_j) − 1, for the record (tests and docs quote it)
};

// Builds the junction of pieces a (left) and b (right) at x_j. Throws Status::internal if an upward jump finds no
// crossing within 10^6 x_j (the fits used here always cross: their ratio f_b/f_a decreases monotonically).
template <class Left, class Right>
FitJunction join_fits(double published, Left a, Right b, const char* what) {
    FitJunction j;
    j.published = published;
    const double fa = a(published).value, fb = b(published).value;
    j.raw_jump = fb / fa - 1.0;
    if (fb <= fa) {
        const double width = std::fmax(std::log(1.25), 3.0 * std::fabs(std::log(fb / fa)));
        j.blend_width = fb == fa ? 0.0 : width;
        j.end = fb == fa ? published : published * std::exp(width);
        return j;
    }
    auto above = [&](double x) { return b(x).value > a(x).value; };
    double lo = published, hi = 2.0 * published;
    while (above(hi)) {
        lo = hi;
        hi *= 2.0;
        if (hi > 1e6 * published)
            fail(Status::internal, std::string(what) + ": the fits do not cross above x = " + format_value(published));
    }
    for (int i = 0; i < 200 && hi - lo > 4.0 * (hi * 2.220446049250313e-16); ++i) {
        const double mid = 0.5 * (lo + hi);
        (above(mid) ? lo : hi) = mid;
    }
    j.end = hi; // b(end) <= a(end), and a(x) < b(x) one ulp-scale step below: the switch is continuous
    return j;
}

// Whether the joined curve at x takes the left piece a, the right piece b, or both (the blend window): a caller
// computes a piece only for the lanes that need it (any), then joins the values with joined_fit.
template <class T>
mask_t<T> needs_left(const FitJunction& j, T x) {
    return x < j.end;
}
template <class T>
mask_t<T> needs_right(const FitJunction& j, T x) {
    return j.blend_width == 0.0 ? !(x < j.end) : x > j.published;
}

// The blend of the two pieces' logarithms at x in the window (x_j, x_j e^W) (lane-generic; kernels/lane_math.hpp's
// lane_log and lane_exp: glibc's for one contact).
template <class T>
BasicFitValue<T> blended_fit(const FitJunction& j, T x, const BasicFitValue<T>& fa, const BasicFitValue<T>& fb) {
    const T t = lane_log(x / j.published) / j.blend_width;
    const T s = t * t * (3.0 - 2.0 * t);
    const T ds_dx = 6.0 * t * (1.0 - t) / (x * j.blend_width);
    const T log_ratio = lane_log(fb.value / fa.value);
    BasicFitValue<T> r;
    r.value = lane_exp((1.0 - s) * lane_log(fa.value) + s * lane_log(fb.value));
    r.slope = r.value * ((1.0 - s) * fa.slope / fa.value + s * fb.slope / fb.value + ds_dx * log_ratio);
    return r;
}

// The joined curve at x > 0 from the two pieces' values there (lane-generic; a piece a lane does not need may hold
// anything). Left of the junction it is a, right of it b, and in a blend window the blend above, computed only when
// some lane is in it.
template <class T>
BasicFitValue<T> joined_fit(const FitJunction& j, T x, const BasicFitValue<T>& fa, const BasicFitValue<T>& fb) {
    if (j.blend_width == 0.0) return choose(x < j.end, fa, fb);
    const BasicFitValue<T> r = choose(x <= j.published, fa, fb);
    const mask_t<T> window = (x > j.published) & (x < j.end);
    if (!some(window)) return r;
    return choose(window, blended_fit(j, x, fa, fb), r);
}

// The same for one x with the pieces as functions, each evaluated only where the curve takes it: one contact (the
// handle and the scalar batch: branches instead of the masks and selects above, which cost a contact instructions)
// and law creation.
template <class Left, class Right>
FitValue evaluate_junction(const FitJunction& j, double x, Left a, Right b) {
    if (j.blend_width == 0.0) return x < j.end ? a(x) : b(x);
    if (x <= j.published) return a(x);
    if (x >= j.end) return b(x);
    return blended_fit(j, x, a(x), b(x));
}

}  // namespace epcontact
