// Hertz (1882) elastic contact of two spheres; Johnson, Contact Mechanics (1985), Sect. 4.2.
// F = k δ^{3/2}, k = (4/3) E* √R*; contact radius a = √(R* δ); dF/dδ = (3/2) k √δ = 2 E* a.
// These free functions are the one place of the Hertz formulas: every law with a Hertzian branch calls them.
#pragma once

#include <array>
#include <cmath>

#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/law_setup.hpp"
#include "epcontact/core/laws/common/law_parameters.hpp"
#include "epcontact/core/response.hpp"

namespace epcontact {

// (4/3) E* √R, the Hertz constant k of a contact with radius of curvature R (R* when loading, R_un on unloading).
template <class T>
T hertz_constant(double effective_modulus, T radius) {
    return (4.0 / 3.0) * effective_modulus * root(radius);
}

template <class T>
struct HertzTerms {
    T force, stiffness, contact_radius;
};

// The Hertz response at overlap δ > 0 (measured from where the elastic curve starts) for a curvature radius R.
// Written around a = √(R δ) so that one square root serves force, stiffness and contact radius:
// F = (4/3) E* a δ, dF/dδ = 2 E* a. Lane-generic (kernels/lanes.hpp).
template <class T>
HertzTerms<T> hertz_terms(double effective_modulus, T radius, T overlap) {
    const T a = root(radius * overlap);
    return HertzTerms<T>{(4.0 / 3.0) * effective_modulus * a * overlap, 2.0 * effective_modulus * a, a};
}

inline NormalResponse hertz_response(double effective_modulus, double radius, double overlap, Branch branch) {
    const HertzTerms<double> h = hertz_terms(effective_modulus, radius, overlap);
    return NormalResponse{h.force, h.stiffness, h.contact_radius, branch};
}

// The Hertz force alone (e.g. the elastic force a law would carry at its maximum overlap).
inline double hertz_force(double effective_modulus, double radius, double overlap) {
    return hertz_response(effective_modulus, radius, overlap, Branch::elastic).force;
}

struct Hertz {
    static constexpr LawId id{1}; // EPC_LAW_HERTZ
    static constexpr const char* name = "hertz";
    static constexpr const char* source = "Hertz (1882); Johnson, Contact Mechanics (1985) Sect. 4.2";
    static constexpr bool closed_form = true;
    static constexpr bool yields = false;
    static constexpr int state_size = 0;
    static constexpr std::array<const char*, 0> slot_names{};
    static constexpr std::array<ParameterSpec, 0> parameter_specs{};
    using State = std::array<double, state_size>;

    struct Parameters {
        using law = Hertz;
        PairProperties pair;
    };

    static Parameters make(const LawSetup& setup) { return Parameters{pair_properties(setup, yields)}; }

    // Separated (all zero) unless the overlap is positive.
    template <class T>
    static LaneResponse<T> update_lanes(const Parameters& p, T radius, T overlap, std::array<T, 0>&) {
        const mask_t<T> touching = overlap > 0.0;
        const HertzTerms<T> h = hertz_terms(p.pair.effective_modulus, radius, overlap);
        const T zero(0.0);
        return LaneResponse<T>{choose(touching, h.force, zero), choose(touching, h.stiffness, zero),
                               choose(touching, h.contact_radius, zero),
                               choose(touching, T(branch_code(Branch::elastic)), T(branch_code(Branch::separated)))};
    }
    EPC_SCALAR_INLINE static NormalResponse update(const Parameters& p, double effective_radius, double overlap, State& s) {
        return to_response(update_lanes(p, effective_radius, overlap, s));
    }
};

}  // namespace epcontact
