// Jackson & Green (2005), J. Tribol., "A finite element study of elasto-plastic hemispherical contact against a
// rigid flat": an empirical loading fit to FEM of a deformable sphere on a rigid flat; with a choice of two unloading
// laws from the literature. Equations as in docs/physics.md "jackson_green" (loading and the unloading laws usable with it):
// [verified] against the papers unless marked [unverified] here.
//
// Loading, with δ_c the critical interference and x = δ/δ_c:
//   δ_c = (π C σ_y / (2E'))² R,  P_c = (4/3)(R/E')² (C π σ_y/2)³,  C = 1.295 exp(0.736 ν)
//   x < 1.9:  Hertz, P = (4/3) E' √R δ^{3/2}
//   x ≥ 1.9:  P/P_c = exp(−¼ x^{5/12}) x^{3/2} + (4 H_G/(C σ_y)) [1 − exp(−x^{5/9}/25)] x
//   H_G/σ_y = 2.84 [1 − exp(−0.82 (a/R)^{−0.7})]    — the original JG (2005) hardness form [unverified; the same
//             expression appears in an independent public implementation]. Chosen over the later variant
//             2.84 − 0.92 [1 − cos(π a/R)] because this law is JG (2005) as published, not a later revision.
//   a = √(R δ) (x/1.9)^{B/2},  B = 0.14 exp(23 σ_y/E')   (JG's contact radius fit; also the reported radius)
//
// Mapping our pair (E*, R*, σ_y, ν) onto the fit. The fit's deformable sphere is the body that yields first
// (yielding_body.hpp): σ_y and ν are its own, C is its yield-pressure factor A_y (so C σ_y = p_y and δ_c is the
// project's δ_y), and E' is its own plane-strain modulus E/(1−ν²). With λ = E'/E* the pair is mapped onto the fit's
// sphere of radius R = λR* at interference δ/λ: the Hertz part, δ/δ_c and P_c are then independent of λ (they are
// exactly our Hertz law, δ_y and F_y), and λ only enters the non-Hertzian terms through σ_y/E' in B and a/R in H_G.
// This is exact in the two configurations the literature covers: a sphere on a rigid flat (λ = 1, R = R*) and two
// identical spheres (λ = 2: each sphere, radius 2R* = R, presses the frictionless symmetry plane with half the
// approach, the convention of docs/physics.md). For other pairs it interpolates; the fit itself does not cover them. (Using
// R = R*, E' = E* for identical steel spheres instead would lower the force by 0.3 % at x = 10 and by 7 % at
// x = 100, through H_G and B.)
//
// Continuity at x = 1.9 (fit_junction.hpp). The published pieces do not meet: P_fit/P_Hertz − 1 at x = 1.9 is
// +0.47 % for steel (ν = 0.3, E/σ_y = 210), +7.5 % at ν = 0, −3.4 % at ν = 0.499, and −7.1 % at ν = 0.499 with
// E/σ_y = 10. Above Hertz (upward jump): Hertz continues past 1.9 to the crossing with the fit (x = 2.006 for steel,
// 4.14 at ν = 0). Below Hertz: a C¹ log blend over [1.9, 1.9 e^W], W ≥ ln 1.25. The fit is used unchanged elsewhere.
//
// Unloading and re-loading below the maximum δ_m (x_m = δ_m/δ_c), shape F = F_m s^n (unloading_curve.hpp):
//   parameter 0, unloading_model:
//     0 (default) Jackson, Chusoipin & Green (2005), J. Tribol.: n = 3/2 (Hertz on R_p, R_p from force continuity),
//         δ_res = 1.02 δ_m [1 − ((x_m + 5.9)/6.9)^{−0.54}]. Beyond x_m = 1000 the ratio δ_res/δ_m is held at its
//         value there (0.951) [choice]: the published expression would pass δ_res = δ_m at x_m ≈ 1.0·10^4.
//     1 Etsion, Kligerman & Kadin (2005) [unverified], with the two changes in etsion_unloading.hpp.
//   x_m ≤ 1 (never yielded): Hertz, δ_res = 0. Both laws give δ_res → 0 and n → 3/2 as x_m → 1, so the
//   unloading curve is continuous in δ_m. The contact opens at δ_res; re-loading retraces the unloading curve up to
//   δ_m, then the virgin curve resumes.
// Branches: elastic for δ ≤ δ_c (and below a maximum ≤ δ_c); plastic on virgin loading past δ_c — the force stays
// Hertzian to 1.9 δ_c but the contact has yielded (δ_res > 0 from there); unloading below a maximum > δ_c.
//
// State: the maximum overlap only (F_m and a_m are recomputed from the virgin curve when needed). All zero = fresh.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "epcontact/core/error.hpp"
#include "epcontact/core/kernels/lane_math.hpp"
#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/laws/common/etsion_unloading.hpp"
#include "epcontact/core/laws/common/fit_junction.hpp"
#include "epcontact/core/laws/hertz.hpp"
#include "epcontact/core/laws/common/law_parameters.hpp"
#include "epcontact/core/law_setup.hpp"
#include "epcontact/core/stored_state.hpp"
#include "epcontact/core/material.hpp"
#include "epcontact/core/response.hpp"
#include "epcontact/core/laws/common/unloading_curve.hpp"
#include "epcontact/core/laws/common/yielding_body.hpp"

namespace epcontact {

struct JacksonGreen : MaxOverlapHistory {
    static constexpr LawId id{4}; // EPC_LAW_JACKSON_GREEN
    static constexpr const char* name = "jackson_green";
    static constexpr const char* source =
        "Jackson & Green (2005) J. Tribol.; unloading: Jackson, Chusoipin & Green (2005) J. Tribol. (default) or "
        "Etsion, Kligerman & Kadin (2005) Int. J. Solids Struct.";
    static constexpr bool closed_form = true;
    static constexpr bool yields = true;
    static constexpr std::array<ParameterSpec, 1> parameter_specs{
        choice_parameter("unloading_model", "unloading: 0 Jackson, Chusoipin & Green (2005), 1 Etsion, Kligerman & Kadin (2005)", 2)};
    enum Unloading { jackson_chusoipin_green = 0, etsion_kligerman_kadin = 1 };

    static constexpr double hertz_limit = 1.9;      // δ/δ_c below which the published fit is Hertz
    static constexpr double residual_cap = 1000.0; // δ_m/δ_c beyond which JCG's δ_res/δ_m is held
    static constexpr double log_hertz_limit = 0.64185388617239477599; // ln 1.9

    struct Parameters {
        using law = JacksonGreen;
        PairProperties pair;
        double yield_ratio = 0.0;     // δ_c/R* = (π p_y/(2E*))²
        double pressure_factor = 0.0; // C = p_y/σ_y of the yielding body
        double exponent_b = 0.0;      // B = 0.14 exp(23 σ_y/E')
        double radius_scale = 1.0;    // λ = E'/E*: the fit's R = λ R*
        FitJunction junction;         // Hertz → fit at x = 1.9
        int unloading = jackson_chusoipin_green;
    };

    template <class T>
    static BasicFitValue<T> hertz_fit(T x) {
        const T r = root(x);
        return {x * r, 1.5 * r};
    }

    // The published fit P/P_c(x) for x > 0 and its derivative, with the contact-radius factor (x/1.9)^{B/2}.
    // Lane-generic; the powers and exponentials are kernels/lane_math.hpp's (glibc's for one contact; for a vector
    // the polynomials, every power of x from one ln x and both powers of u from one ln u).
    template <class T>
    struct Fit {
        BasicFitValue<T> f;
        T radius_factor;
    };
    template <class T>
    static T radius_factor(const Parameters& p, const PowerBase<T>& x) {
        return power_of(divided(x, hertz_limit, log_hertz_limit), 0.5 * p.exponent_b);
    }
    template <class T>
    static Fit<T> published_fit_lanes(const Parameters& p, T x) {
        const PowerBase<T> base = power_base(x);
        const T x512 = power_of(base, 5.0 / 12.0);
        const T t1 = lane_exp(-0.25 * x512) * x * root(x);
        const T dt1 = t1 * (1.5 - 0.25 * (5.0 / 12.0) * x512) / x;
        // a/R = √(R* δ)(x/1.9)^{B/2} / (λ R*) = √(x δ_c/R*) (x/1.9)^{B/2} / λ
        const T factor = radius_factor(p, base);
        const T u = root(x * p.yield_ratio) * factor / p.radius_scale;
        const T du = u * 0.5 * (1.0 + p.exponent_b) / x;
        const PowerBase<T> base_u = power_base(u);
        const T e2 = lane_exp(-0.82 * power_of(base_u, -0.7));
        const T hardness = 2.84 * (1.0 - e2); // H_G/σ_y
        const T dhardness = -2.84 * e2 * (0.82 * 0.7) * power_of(base_u, -1.7) * du;
        const T x59 = power_of(base, 5.0 / 9.0);
        const T g = -lane_expm1(-x59 / 25.0);
        const T dg = lane_exp(-x59 / 25.0) * (5.0 / 9.0) * x59 / (25.0 * x);
        const double k = 4.0 / p.pressure_factor;
        const T t2 = k * hardness * g * x;
        const T dt2 = k * (dhardness * g * x + hardness * dg * x + hardness * g);
        return {{t1 + t2, dt1 + dt2}, factor};
    }
    static FitValue published_fit(const Parameters& p, double x) { return published_fit_lanes(p, x).f; }

    static Parameters make(const LawSetup& setup) {
        Parameters p;
        p.pair = pair_properties(setup, yields);
        const YieldingBody body = yielding_body(setup);
        p.yield_ratio = yield_overlap_per_radius(p.pair.effective_modulus, p.pair.yield_pressure);
        p.pressure_factor = body.yield_pressure_factor;
        // The contact-radius fit B = 0.14 exp(23 σ_y/E') is FEM-fitted for yield strains ~1e-3; at σ_y/E' = 1 (inside
        // the magnitude bounds) B = 1.4e9 and (x/1.9)^{B/2} overflows to Inf (stress test MagnitudeBounds found it).
        // Up to σ_y/E' = 0.1 (B <= 1.4, ten times any real material's yield strain) every power stays finite.
        const double yield_strain = body.yield_stress / body.plane_strain_modulus;
        if (!(yield_strain <= 0.1))
            fail(Status::unsupported, std::string(name) + ": yield_stress / (E/(1-nu^2)) = " + format_value(yield_strain) +
                                          " (yield_stress = " + format_value(body.yield_stress) +
                                          " Pa): must be <= 0.1 for the fit's contact radius (B = 0.14 exp(23 sigma_y/E'))");
        p.exponent_b = 0.14 * std::exp(23.0 * yield_strain);
        p.radius_scale = body.plane_strain_modulus / p.pair.effective_modulus;
        p.unloading = static_cast<int>(read_parameter<JacksonGreen>(setup, 0));
        p.junction = join_fits(hertz_limit, hertz_fit<double>, [&](double x) { return published_fit(p, x); },
                               "jackson_green: Hertz and the fit at 1.9 delta_c");
        return p;
    }

    // The virgin loading curve at δ > 0, lane-generic (kernels/lanes.hpp): Hertz, and past δ_c the joined fit and
    // the contact-radius fit, only for the contacts in `active` past δ_c.
    template <class T>
    using Loading = VirginLoading<T>;
    template <class T>
    static Loading<T> loading(const Parameters& p, T radius, T overlap, mask_t<T> active) {
        const T critical = p.yield_ratio * radius;
        const HertzTerms<T> h = hertz_terms(p.pair.effective_modulus, radius, overlap);
        Loading<T> r{h.force, h.stiffness, h.contact_radius, !(overlap <= critical)};
        const mask_t<T> fitted = active & r.plastic;
        if (!any(fitted)) return r;
        const T critical_force = hertz_constant(p.pair.effective_modulus, radius) * critical * root(critical);
        if constexpr (is_one_contact<T>) {
            // One contact (fitted, so past δ_c): the piece its x is on, with branches (evaluate_junction); the
            // radius factor from the fit's evaluation when it ran, else its own power past 1.9 δ_c.
            const double x = overlap / critical;
            double factor = 1.0;
            bool fit_ran = false;
            const FitValue f = evaluate_junction(p.junction, x, hertz_fit<double>, [&](double y) {
                const Fit<double> fit = published_fit_lanes(p, y);
                factor = fit.radius_factor;
                fit_ran = true;
                return fit.f;
            });
            if (!fit_ran && x > hertz_limit) factor = radius_factor(p, power_base(x));
            r.force = critical_force * f.value;
            r.stiffness = critical_force / critical * f.slope;
            r.contact_radius = h.contact_radius * factor;
            return r;
        }
        // Lanes not fitted compute at x = 2 (a valid argument; their values are not selected).
        const T x = choose(fitted, overlap / critical, T(2.0));
        BasicFitValue<T> left, right;
        T factor(1.0);
        if (any(needs_left(p.junction, x))) left = hertz_fit(x);
        if (any(fitted & needs_right(p.junction, x))) {
            const Fit<T> fit = published_fit_lanes(p, x);
            right = fit.f;
            factor = fit.radius_factor;
        } else if (any(x > hertz_limit)) {  // Hertz's force past 1.9 δ_c (an upward jump), the fit's radius
            factor = radius_factor(p, power_base(x));
        }
        factor = choose(x > hertz_limit, factor, T(1.0));
        const BasicFitValue<T> f = joined_fit(p.junction, x, left, right);
        r.force = choose(r.plastic, critical_force * f.value, r.force);
        r.stiffness = choose(r.plastic, critical_force / critical * f.slope, r.stiffness);
        r.contact_radius = choose(r.plastic, h.contact_radius * factor, r.contact_radius);
        return r;
    }

    // Residual overlap ratio δ_res/δ_m and exponent n of the unloading curve from x_m = δ_m/δ_c > 1 (lane-generic).
    template <class T>
    static BasicEtsionUnloading<T> unloading_shape(const Parameters& p, T x) {
        if (p.unloading == etsion_kligerman_kadin) return etsion_unloading(x);
        const T capped = choose(x < residual_cap, x, T(residual_cap));
        return {1.02 * (1.0 - lane_pow((capped + 5.9) / 6.9, -0.54)), T(1.5)};
    }

    // Every branch is evaluated and selected by masks (lane-generic, kernels/lanes.hpp: the handle, the scalar and
    // the vector batch kernel all run this code), except that a branch no lane is on is skipped (any(mask)) and that
    // one contact takes the virgin curve at δ or at δ_m by a branch (below).
    template <class T>
    static LaneResponse<T> update_lanes(const Parameters& p, T radius, T overlap, std::array<T, state_size>& s) {
        using M = mask_t<T>;
        const T zero(0.0);
        const M touching = overlap > 0.0;
        LaneResponse<T> r{zero, zero, zero, T(branch_code(Branch::separated))};
        if (!any(touching)) return r;  // apart: no force, the maximum stays
        const T dmax = s[max_overlap];
        const M loading_now = touching & (overlap >= dmax);
        // Below a maximum ≤ δ_c the contact never yielded and unloads along Hertz, i.e. the virgin curve.
        const T xmax = dmax / (p.yield_ratio * radius);
        const M yielded = !(xmax <= 1.0);
        const M unloading = touching & (!loading_now) & yielded;
        const M on_virgin = loading_now | (touching & (!yielded));
        // The unloading curve from the virgin curve's point at δ_m (its force and contact radius, not its slope).
        const auto unload = [&](const Loading<T>& at_max) {
            // Lanes not unloading compute at x_m = 2 (a valid argument; their values are not selected).
            const BasicEtsionUnloading<T> shape = unloading_shape(p, choose(unloading, xmax, T(2.0)));
            return unloading_lanes(BasicUnloadingCurve<T>{dmax, at_max.force, at_max.contact_radius,
                                                          shape.residual_ratio * dmax, shape.exponent},
                                   overlap);
        };
        // A contact needs the virgin curve either at δ (on it) or at δ_m (unloading), never both. A vector evaluates
        // it once, at δ or δ_m lane by lane; one contact (T = double) branches, so that at δ_m the curve's slope,
        // which unloading does not use, is not computed (the compiler drops it: the fit's u^−1.7 and e^(−x^(5/9)/25)).
        Loading<T> virgin{zero, zero, zero, M(loading_now)};
        LaneResponse<T> unloaded = r;
        if constexpr (is_one_contact<T>) {
            if (on_virgin) virgin = loading(p, radius, overlap, true);
            if (unloading) unloaded = unload(loading(p, radius, dmax, true));
        } else {
            virgin = loading(p, radius, choose(unloading, dmax, overlap), on_virgin | unloading);
            if (any(unloading)) unloaded = unload(virgin);
        }
        s[max_overlap] = choose(loading_now, overlap, dmax);
        select_virgin_or_unloading(r, on_virgin, unloading, virgin, unloaded);
        return r;
    }
    EPC_SCALAR_INLINE static NormalResponse update(const Parameters& p, double effective_radius, double overlap, State& s) {
        return to_response(update_lanes(p, effective_radius, overlap, s));
    }
};

}  // namespace epcontact
