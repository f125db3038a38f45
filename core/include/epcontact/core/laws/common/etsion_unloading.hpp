// Etsion, Kligerman & Kadin (2005), Int. J. Solids Struct., unloading of an elastic–plastic loaded sphere
// [unverified: docs/physics.md "jackson_green", its unloading laws; constants not checked against the paper]:
//   F/F_max = ((δ − δ_res)/(δ_max − δ_res))^n,   n = 1.5 (δ_max/δ_c)^{−0.0331},
//   δ_res/δ_max = [1 − (δ_max/δ_c)^{−0.28}] [1 − (δ_max/δ_c)^{−0.69}],   fitted for 1 < δ_max/δ_c ≤ 110.
// Used by jackson_green (option) and kogut_etsion (default). Two changes, both stated where the laws use it:
//   - stability: for 1 < δ_max/δ_c < 1.205 the published exponent is slightly below (3/2)(1 − δ_res/δ_max), which
//     puts the unloading curve above the (Hertzian) loading curve just below the turning point, so a small
//     unload–reload loop would return more work than it took. There n is raised to that bound (a change of at most
//     0.15 % in n; see unloading_curve.hpp for the condition).
//   - beyond the fitted range (δ_max/δ_c > 110): δ_res/δ_max keeps following the formula (it tends to 1, the fully
//     plastic trend), and n is held at its value at 110 (1.284), so that n ≥ 1 and the unloading stiffness stays
//     finite at the opening point (the formula's n would fall below 1 past δ_max/δ_c ≈ 2·10^5).
#pragma once

#include "epcontact/core/kernels/lane_math.hpp"
#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/laws/common/unloading_curve.hpp"

namespace epcontact {

// Over a lane type T (kernels/lanes.hpp).
template <class T>
struct BasicEtsionUnloading {
    T residual_ratio = 0.0; // δ_res/δ_max
    T exponent = 1.5;       // n
};
using EtsionUnloading = BasicEtsionUnloading<double>;

// x = δ_max/δ_c > 1. The powers of x share its PowerBase (kernels/lane_math.hpp: std::pow for one contact, one
// logarithm for a vector).
template <class T>
BasicEtsionUnloading<T> etsion_unloading(T x) {
    BasicEtsionUnloading<T> u;
    const PowerBase<T> base = power_base(x);
    u.residual_ratio = (1.0 - power_of(base, -0.28)) * (1.0 - power_of(base, -0.69));
    const T published = 1.5 * power_of(choose(x < 110.0, base, power_base(T(110.0))), -0.0331);
    const T stable = minimum_stable_exponent(u.residual_ratio);
    u.exponent = choose(published < stable, stable, published);
    return u;
}

}  // namespace epcontact
