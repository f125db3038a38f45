// Kogut & Etsion (2002), J. Appl. Mech., "Elastic-plastic contact analysis of a sphere and a rigid flat": power-law
// fits to FEM of the loading (docs/physics.md "kogut_etsion"; the fits [verified] against the published code):
//   x = ω/ω_c,  ω_c = (π K H/(2E))² R,  F_c = (4/3) E √R ω_c^{3/2}
//   x ≤ 1: Hertz;   1 ≤ x ≤ 6: F/F_c = 1.03 x^{1.425};   6 ≤ x ≤ 110: F/F_c = 1.40 x^{1.263};
//   x > 110: F = 2π R ω H (fully plastic, the truncated-sphere area 2πRω times the hardness).
// Choices (stated, and checked in tests/laws):
//   - ω_c is the project's δ_y (p_y = A_y σ_y, A_y = 1.295 exp(0.736 ν) by default) rather than KE's own
//     K H = (0.454 + 0.41 ν) 2.8 σ_y. The two agree to 0.04 % at ν = 0.3 and within 2 % for ν in [0, 0.5).
//   - H = 2.8 σ_y (KE's hardness), σ_y of the body that yields first; the fully plastic branch is then
//     F/F_c = 3 x H/p_y [derived], independent of how the pair is mapped onto the fit (all pieces are functions of x).
//   - Continuity (fit_junction.hpp). The published pieces jump: +3.0 % at x = 1 and +1.7 % at x = 6 (any material);
//     at x = 110 the fully plastic line lies 3·110·(2.8/A_y)/(1.40·110^{1.263}) − 1 away from the 6–110 fit:
//     +7.9 % at ν = 0.3, +35 % at ν = 0, −6.8 % at ν = 0.499 (the sign changes at ν = 0.403). Upward jumps switch
//     where the pieces cross (x = 1.483, x = 6.649, and x = 147 at ν = 0.3, 340 at ν = 0); downward jumps blend
//     over [110, 110 e^W].
//   - Contact radius on loading: the Hertzian √(R* δ) (KE's own area fits are not used).
// Unloading (KE 2002 has none), parameter 0, unloading_model:
//   0 (default) Etsion, Kligerman & Kadin (2005), same group and the same normalisation by ω_c
//       (etsion_unloading.hpp, [unverified] constants, with its two stated changes);
//   1 Thornton-type: Hertz on R_un = R* F_H(δ_m)/F_m from δ_res = δ_m (1 − F_m/F_H(δ_m)), F_H the Hertz force —
//       Thornton (1997) Eq. 3 with δ_min from force continuity; algebraically the same as Brake's (2015)
//       unloading [derived]. Needs F_m ≤ F_H(δ_m), which the loading curve guarantees (F/δ^{3/2} non-increasing).
//   Below a maximum ≤ ω_c the contact never yielded and unloads along Hertz. Re-loading retraces the unloading curve
//   up to the maximum; the contact opens at δ_res. State: the maximum overlap (all zero = fresh contact).
#pragma once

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

struct KogutEtsion : MaxOverlapHistory {
    static constexpr LawId id{6}; // EPC_LAW_KOGUT_ETSION
    static constexpr const char* name = "kogut_etsion";
    static constexpr const char* source =
        "Kogut & Etsion (2002) J. Appl. Mech.; unloading: Etsion, Kligerman & Kadin (2005) Int. J. Solids Struct. "
        "(default) or Thornton (1997)";
    static constexpr bool closed_form = true;
    static constexpr bool yields = true;
    static constexpr std::array<ParameterSpec, 1> parameter_specs{
        choice_parameter("unloading_model", "unloading: 0 Etsion, Kligerman & Kadin (2005), 1 Thornton-type", 2)};
    enum Unloading { etsion_kligerman_kadin = 0, thornton = 1 };
    static constexpr double hardness_ratio = 2.8; // H/σ_y

    struct Parameters {
        using law = KogutEtsion;
        PairProperties pair;
        double yield_ratio = 0.0;       // ω_c/R* = (π p_y/(2E*))²
        double plastic_slope = 0.0;     // 3 H/p_y: the fully plastic branch is f = plastic_slope · x
        std::array<FitJunction, 3> junctions; // at x = 1, 6, 110
        int unloading = etsion_kligerman_kadin;
    };

    template <class T>
    static BasicFitValue<T> hertz_fit(T x) {
        const T r = root(x);
        return {x * r, 1.5 * r};
    }
    static constexpr double low_coefficient = 1.03, low_exponent = 1.425;   // 1 ≤ x ≤ 6
    static constexpr double high_coefficient = 1.40, high_exponent = 1.263; // 6 ≤ x ≤ 110
    static FitValue low_fit(double x) { return power_fit(low_coefficient, low_exponent, x); }
    static FitValue high_fit(double x) { return power_fit(high_coefficient, high_exponent, x); }

    static Parameters make(const LawSetup& setup) {
        Parameters p;
        p.pair = pair_properties(setup, yields);
        const YieldingBody body = yielding_body(setup);
        p.yield_ratio = yield_overlap_per_radius(p.pair.effective_modulus, p.pair.yield_pressure);
        p.plastic_slope = 3.0 * hardness_ratio / body.yield_pressure_factor;
        p.unloading = static_cast<int>(read_parameter<KogutEtsion>(setup, 0));
        const double slope = p.plastic_slope;
        auto plastic_fit = [slope](double x) { return FitValue{slope * x, slope}; };
        p.junctions[0] = join_fits(1.0, hertz_fit<double>, low_fit, "kogut_etsion at x = 1");
        p.junctions[1] = join_fits(6.0, low_fit, high_fit, "kogut_etsion at x = 6");
        p.junctions[2] = join_fits(110.0, high_fit, plastic_fit, "kogut_etsion at x = 110");
        if (!(p.junctions[0].end <= p.junctions[1].published && p.junctions[1].end <= p.junctions[2].published))
            fail(Status::internal, "kogut_etsion: the junctions of the fits overlap");
        return p;
    }

    // The joined fit F/F_c at x > 0, lane-generic: Hertz, the two power laws (kernels/lane_math.hpp: std::pow for
    // one contact, from one ln x for a vector) and the fully plastic line, joined at x = 1, 6 and 110; a piece is
    // computed only if some lane needs it.
    template <class T>
    static BasicFitValue<T> loading_fit(const Parameters& p, T x) {
        if constexpr (is_one_contact<T>) {
            // One contact: the one junction its x is at, with branches (evaluate_junction).
            if (x < p.junctions[0].end) return evaluate_junction(p.junctions[0], x, hertz_fit<double>, low_fit);
            if (x < p.junctions[1].end) return evaluate_junction(p.junctions[1], x, low_fit, high_fit);
            const double slope = p.plastic_slope;
            return evaluate_junction(p.junctions[2], x, high_fit, [slope](double y) { return FitValue{slope * y, slope}; });
        }
        using M = mask_t<T>;
        const FitJunction& j0 = p.junctions[0];
        const FitJunction& j1 = p.junctions[1];
        const FitJunction& j2 = p.junctions[2];
        const M first = x < j0.end, second = (!first) & (x < j1.end), third = !(first | second);
        const M hertz = first & needs_left(j0, x);
        const M low = (first & needs_right(j0, x)) | (second & needs_left(j1, x));
        const M high = (second & needs_right(j1, x)) | (third & needs_left(j2, x));
        BasicFitValue<T> fh, fl, fg, fp;
        if (any(hertz)) fh = hertz_fit(x);
        if (any(low | high)) {
            const PowerBase<T> base = power_base(x);
            if (any(low)) fl = power_fit(low_coefficient, low_exponent, x, base);
            if (any(high)) fg = power_fit(high_coefficient, high_exponent, x, base);
        }
        if (any(third)) fp = BasicFitValue<T>{p.plastic_slope * x, T(p.plastic_slope)};
        BasicFitValue<T> r;
        if (any(first)) r = joined_fit(j0, x, fh, fl);
        if (any(second)) r = choose(second, joined_fit(j1, x, fl, fg), r);
        if (any(third)) r = choose(third, joined_fit(j2, x, fg, fp), r);
        return r;
    }

    // The virgin loading curve at δ > 0, lane-generic (kernels/lanes.hpp): Hertz, and past ω_c the joined fits, only
    // for the contacts in `active` past ω_c.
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
        // Lanes not fitted compute at x = 2 (a valid argument; their values are not selected).
        const BasicFitValue<T> f = loading_fit(p, choose(fitted, overlap / critical, T(2.0)));
        r.force = choose(r.plastic, critical_force * f.value, r.force);
        r.stiffness = choose(r.plastic, critical_force / critical * f.slope, r.stiffness);
        return r;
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
        // Below a maximum ≤ ω_c the contact never yielded and unloads along Hertz, i.e. the virgin curve.
        const M below = touching & (!loading_now);
        T xmax = zero;
        M yielded = below;
        if (any(below)) {
            xmax = dmax / (p.yield_ratio * radius);
            yielded = !(xmax <= 1.0);
        }
        const M unloading = below & yielded;
        const M on_virgin = loading_now | (below & (!yielded));
        // The unloading curve from the virgin curve's point at δ_m (its force and contact radius, not its slope).
        const auto unload = [&](const Loading<T>& at_max) {
            T residual = zero, exponent(1.5);
            if (p.unloading == etsion_kligerman_kadin) {
                // Lanes not unloading compute at x_m = 2 (a valid argument; their values are not selected).
                const BasicEtsionUnloading<T> shape = etsion_unloading(choose(unloading, xmax, T(2.0)));
                residual = shape.residual_ratio * dmax;
                exponent = shape.exponent;
            } else {
                const T hertz_force = hertz_constant(p.pair.effective_modulus, radius) * dmax * root(dmax);
                residual = dmax * (1.0 - at_max.force / hertz_force);
            }
            return unloading_lanes(
                BasicUnloadingCurve<T>{dmax, at_max.force, at_max.contact_radius, residual, exponent}, overlap);
        };
        // A contact needs the virgin curve either at δ (on it) or at δ_m (unloading), never both. A vector evaluates
        // it once, at δ or δ_m lane by lane; one contact (T = double) branches, so that at δ_m the curve's slope,
        // which unloading does not use, is not computed (the compiler drops it).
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
