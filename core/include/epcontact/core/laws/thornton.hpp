// Thornton (1997), J. Appl. Mech. 64:383; as written in Rathbone et al. (2015) Eqs. 1–3.
//   loading, δ ≤ δ_y:            F = k δ^{3/2}                     (Hertz, k = (4/3) E* √R*)
//   loading, δ > δ_y:            F = F_y + π p_y R* (δ − δ_y)       (linear plastic)
//   below the maximum (δ_max, F_max): F = k_un (δ − δ_min)^{3/2},   k_un = (4/3) E* √R_un,
//                                R_un = R* k δ_max^{3/2} / F_max    (Eq. 3),
//                                δ_min = δ_max − (F_max / k_un)^{2/3} (force continuity at δ_max)
// Re-loading follows the unloading curve back to δ_max, then the plastic line resumes. If δ_max ≤ δ_y the contact
// never yielded: R_un = R*, δ_min = 0, and unloading is Hertz.
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/laws/hertz.hpp"
#include "epcontact/core/law_setup.hpp"
#include "epcontact/core/laws/common/law_parameters.hpp"
#include "epcontact/core/response.hpp"
#include "epcontact/core/stored_state.hpp"

namespace epcontact {

struct Thornton {
    static constexpr LawId id{2}; // EPC_LAW_THORNTON
    static constexpr const char* name = "thornton";
    static constexpr const char* source = "Thornton (1997) J. Appl. Mech. 64:383; Rathbone et al. (2015) Eqs. 1-3";
    static constexpr bool closed_form = true;
    static constexpr bool yields = true;
    // The previous maximum is all the history Thornton needs.
    static constexpr int state_size = 2;
    static constexpr std::array<const char*, 2> slot_names{"max_overlap_m", "max_force_N"};
    static constexpr std::array<ParameterSpec, 0> parameter_specs{};
    using State = std::array<double, state_size>;
    enum Slot { max_overlap = 0, max_force = 1 };

    struct Parameters {
        using law = Thornton;
        PairProperties pair;
        double yield_ratio; // δ_y / R* = (π p_y / (2E*))²
    };

    static Parameters make(const LawSetup& setup) {
        const PairProperties pair = pair_properties(setup, yields);
        return Parameters{pair, yield_overlap_per_radius(pair.effective_modulus, pair.yield_pressure)};
    }

    // A force of 0 at a positive maximum is possible (a denormal overlap's Hertz force underflows), but only while
    // the maximum is elastic: a yielded maximum always carries F_max > 0, which the unloading radius divides by.
    // Both finite and >= 0, and a yielded maximum needs a force (& rather than &&: no branches in the batch's
    // validation pass).
    // Lane-generic (kernels/lanes.hpp).
    template <class T>
    static mask_t<T> state_valid(const Parameters& p, T effective_radius, const std::array<T, state_size>& s) noexcept {
        const T dmax = s[max_overlap], fmax = s[max_force];
        const mask_t<T> bounded = stored_overlap_valid(dmax, effective_radius) &
                                  stored_force_valid(fmax, p.pair.effective_modulus, effective_radius, dmax);
        return bounded & (!((fmax > 0.0) & (dmax == 0.0))) &
               (!((dmax > p.yield_ratio * effective_radius) & (!(fmax > 0.0))));
    }
    static std::string state_message(const Parameters&, double effective_radius, const State& s) {
        return "(max_overlap_m = " + format_value(s[max_overlap]) + ", max_force_N = " + format_value(s[max_force]) +
               "): both must be finite and >= 0, max_overlap_m <= effective_radius = " + format_value(effective_radius) +
               " m, max_force_N <= the Hertz force at max_overlap_m, and a yielded maximum needs a force";
    }

    // Every branch is evaluated and selected by masks (lane-generic, kernels/lanes.hpp: the handle, the scalar and
    // the vector batch kernel all run this code), except that a branch no lane is on is skipped (any(mask)): one
    // contact per call then pays only for its own branch, and a vector of contacts that are all apart pays nothing.
    // Below a yielded maximum the elastic recovery (F_max/k_un)^{2/3} takes a cube root with libm's bits on every
    // lane (kernels/lane_math.hpp), computed when some contact is there.
    template <class T>
    static LaneResponse<T> update_lanes(const Parameters& p, T radius, T overlap,
                                                        std::array<T, state_size>& s) {
        using M = mask_t<T>;
        const T zero(0.0);
        const M touching = overlap > 0.0;
        LaneResponse<T> r{zero, zero, zero, T(branch_code(Branch::separated))};
        if (!any(touching)) return r;  // apart: no force, the maximum stays
        const double modulus = p.pair.effective_modulus;
        const T dmax = s[max_overlap], fmax = s[max_force];
        const M loading = touching & (overlap >= dmax);
        // The virgin curve: Hertz up to δ_y, then the plastic line; its contact radius is √(R* δ) on both
        // (a_max² = R* δ_max, derived, docs/physics.md "thornton").
        const T yield_overlap = p.yield_ratio * radius;
        const HertzTerms<T> elastic = hertz_terms(modulus, radius, overlap);
        const M plastic = !(overlap <= yield_overlap);
        const M on_plastic = loading & plastic;
        const T plastic_stiffness = M_PI * p.pair.yield_pressure * radius;
        T plastic_force = zero;
        if (any(on_plastic))
            plastic_force = hertz_terms(modulus, radius, yield_overlap).force + plastic_stiffness * (overlap - yield_overlap);
        const T loading_force = choose(plastic, plastic_force, elastic.force);
        // A force that underflowed to 0 (denormal overlaps, absurdly small p_y) is no maximum worth keeping.
        const M store = loading & (loading_force > 0.0);
        s[max_overlap] = choose(store, overlap, dmax);
        s[max_force] = choose(store, loading_force, fmax);
        // Below a maximum that never yielded the contact unloads along Hertz, i.e. the elastic terms above.
        const M yielded = !(dmax <= yield_overlap);
        const M unloading = touching & (!loading) & yielded;
        M on_unloading = unloading;
        HertzTerms<T> unloaded{zero, zero, zero};
        if (any(unloading)) {
            // Divide first: R* · F_Hertz would underflow for tiny radii before the division brings it back.
            const T unloading_radius = radius * (hertz_terms(modulus, radius, dmax).force / fmax);
            // (F_m/K)^{1/3} with libm's bits on every path (kernels/lane_math.hpp's cube_root); lanes not unloading
            // take 1 (a valid argument; their values are not selected).
            const T elastic_recovery =
                cube_root(choose(unloading, fmax / hertz_constant(modulus, unloading_radius), T(1.0)));
            const T residual_overlap = dmax - elastic_recovery * elastic_recovery;
            unloaded = hertz_terms(modulus, unloading_radius, overlap - residual_overlap);
            on_unloading = unloading & (!(overlap <= residual_overlap));
        }
        const M on_elastic = touching & ((loading & (!plastic)) | ((!loading) & (!yielded)));
        r.force = choose(on_elastic, elastic.force,
                         choose(on_plastic, plastic_force, choose(on_unloading, unloaded.force, zero)));
        r.stiffness = choose(on_elastic, elastic.stiffness,
                             choose(on_plastic, plastic_stiffness, choose(on_unloading, unloaded.stiffness, zero)));
        r.contact_radius = choose(on_elastic | on_plastic, elastic.contact_radius,
                                  choose(on_unloading, unloaded.contact_radius, zero));
        r.branch = choose(on_elastic, T(branch_code(Branch::elastic)),
                          choose(on_plastic, T(branch_code(Branch::plastic)),
                                 choose(on_unloading, T(branch_code(Branch::unloading)), r.branch)));
        return r;
    }
    EPC_SCALAR_INLINE static NormalResponse update(const Parameters& p, double effective_radius, double overlap, State& s) {
        return to_response(update_lanes(p, effective_radius, overlap, s));
    }
};

}  // namespace epcontact
