// The elastic unloading (and re-loading) curve below a previous maximum, shared by the laws of the comparison set:
//   F = F_m s^n,   s = (δ − δ_r)/(δ_m − δ_r) ∈ (0, 1],   dF/dδ = n F/(δ − δ_r),   a = a_m √s,
// with (δ_m, F_m, a_m) the overlap, force and contact radius at the maximum, δ_r the residual overlap where the
// contact opens, and n the exponent.
//   - n = 3/2 is Thornton's form: Hertz on a radius R_un = (3F_m/(4E*))² / (δ_m − δ_r)³ measured from δ_r
//     (the two forms are the same curve; writing it in s makes F = F_m exact at the turning point). Its contact
//     radius √(R_un (δ − δ_r)) equals a_m √s whenever R_un is chosen as 4E* a_m³/(3F_m) (Thornton, Brake).
//   - n = 1 is the linear unloading of Walton–Braun and Luding, F = K_U (δ − δ_r).
//   - other n: Etsion, Kligerman & Kadin (2005).
// The contact radius a_m √s shrinks like a Hertz contact's from its value at the maximum (continuous there) to 0
// where the contact opens; laws whose source gives no unloading contact radius use it as stated.
//
// Energy: with a loading curve L(δ) whose F/δ^{3/2} never increases (true of Hertz and of every fitted loading
// curve here), the curve above lies below L on [δ_r, δ_m] — so no unload–reload loop creates energy — if and only
// if n ≥ (3/2)(1 − δ_r/δ_m) [derived: compare ln F_m s^n with ln F_m (δ/δ_m)^{3/2}; their difference has one
// interior extremum, which lies past δ_m exactly under this condition]. n = 3/2 always satisfies it; laws with
// other exponents enforce it (see minimum_stable_exponent).
#pragma once

#include <cmath>

#include "epcontact/core/kernels/lane_math.hpp"
#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/response.hpp"

namespace epcontact {

// Over a lane type T (kernels/lanes.hpp): one contact (UnloadingCurve) or a vector of contacts, each with its own
// curve.
template <class T>
struct BasicUnloadingCurve {
    T max_overlap = 0.0;        // δ_m, m
    T max_force = 0.0;          // F_m, N
    T max_contact_radius = 0.0; // a_m, m
    T residual_overlap = 0.0;   // δ_r, m, in [0, δ_m)
    T exponent = 1.5;           // n
};
using UnloadingCurve = BasicUnloadingCurve<double>;

// The smallest exponent for which the unloading curve stays below a loading curve with F/δ^{3/2} non-increasing.
template <class T>
T minimum_stable_exponent(T residual_ratio) {
    return 1.5 * (1.0 - residual_ratio);
}

// The response at overlap δ < δ_m (callers handle δ ≥ δ_m on the loading curve). Separated at and below δ_r.
// Lane-generic: n = 3/2 and n = 1 take a square root and products; any other n takes s^n (kernels/lane_math.hpp's
// lane_pow: std::pow for one contact, e^{n ln s} for a vector), computed only when some contact is on such a curve.
template <class T>
LaneResponse<T> unloading_lanes(const BasicUnloadingCurve<T>& c, T overlap) {
    using M = mask_t<T>;
    const T zero(0.0);
    const M on_curve = overlap > c.residual_overlap;
    LaneResponse<T> r{zero, zero, zero, T(branch_code(Branch::separated))};
    if (!any(on_curve)) return r;
    const T above_residual = overlap - c.residual_overlap;
    const T s = above_residual / (c.max_overlap - c.residual_overlap);
    const T root_s = root(s);
    const M three_halves = c.exponent == 1.5, linear = c.exponent == 1.0;
    const T scaled = c.max_force * s;
    T force = choose(three_halves, scaled * root_s, scaled);
    const M general = on_curve & (!(three_halves | linear));
    if (some(general)) force = choose(general, c.max_force * lane_pow(s, c.exponent), force);
    r.force = choose(on_curve, force, zero);
    r.stiffness = choose(on_curve, c.exponent * force / above_residual, zero);
    r.contact_radius = choose(on_curve, c.max_contact_radius * root_s, zero);
    r.branch = choose(on_curve, T(branch_code(Branch::unloading)), r.branch);
    return r;
}

inline NormalResponse unloading_response(const UnloadingCurve& c, double overlap) {
    return to_response(unloading_lanes(c, overlap));
}

// A point of a law's virgin loading curve (lane-generic), with whether it lies past yield.
template <class T>
struct VirginLoading {
    T force, stiffness, contact_radius;
    mask_t<T> plastic;
};

// The response of a law that is, per lane, on its virgin curve (on_virgin: loading, or below a maximum it never
// yielded at), on its unloading curve (unloading) or apart (r as it was): force, stiffness and contact radius
// selected by masks, and the branch plastic or elastic on the virgin curve.
template <class T>
void select_virgin_or_unloading(LaneResponse<T>& r, mask_t<T> on_virgin, mask_t<T> unloading,
                                const VirginLoading<T>& virgin, const LaneResponse<T>& unloaded) {
    const T zero(0.0);
    r.force = choose(on_virgin, virgin.force, choose(unloading, unloaded.force, zero));
    r.stiffness = choose(on_virgin, virgin.stiffness, choose(unloading, unloaded.stiffness, zero));
    r.contact_radius = choose(on_virgin, virgin.contact_radius, choose(unloading, unloaded.contact_radius, zero));
    r.branch = choose(on_virgin & virgin.plastic, T(branch_code(Branch::plastic)),
                      choose(on_virgin, T(branch_code(Branch::elastic)), choose(unloading, unloaded.branch, r.branch)));
}

}  // namespace epcontact
