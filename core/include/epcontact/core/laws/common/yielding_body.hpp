// The body of a pair that yields first, for laws whose fits need more than the contact yield pressure p_y:
// its yield stress σ_y, Poisson's ratio ν, plane-strain modulus E/(1−ν²) and factor A_y = p_y/σ_y.
// Same rule as pair_properties(): the deformable body with the smaller A_y σ_y (body 1 on a tie; a rigid flat
// never yields).
#pragma once

#include "epcontact/core/law_setup.hpp"
#include "epcontact/core/material.hpp"

namespace epcontact {

struct YieldingBody {
    double yield_stress = 0.0;          // σ_y, Pa
    double poisson_ratio = 0.0;         // ν
    double plane_strain_modulus = 0.0;  // E/(1−ν²), Pa
    double yield_pressure_factor = 0.0; // A_y = p_y/σ_y (the config's override, else 1.295 exp(0.736 ν))
};

// Call after pair_properties(setup, true) has validated the setup.
inline YieldingBody yielding_body(const LawSetup& setup) {
    auto of = [&](const Material& m) {
        const double factor =
            setup.yield_pressure_factor > 0.0 ? setup.yield_pressure_factor : default_yield_pressure_factor(m.poisson_ratio);
        return YieldingBody{m.yield_stress, m.poisson_ratio, 1.0 / plane_strain_compliance(m), factor};
    };
    const YieldingBody first = of(setup.material1);
    if (setup.second_body != SecondBody::sphere) return first;
    const YieldingBody second = of(setup.material2);
    return second.yield_pressure_factor * second.yield_stress < first.yield_pressure_factor * first.yield_stress
               ? second
               : first;
}

}  // namespace epcontact
