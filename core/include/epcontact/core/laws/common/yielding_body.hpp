// The body of a pair that yields first, for laws whose fits need more than the contact yield pressure p_y:
// its yield stress σ_y, Poisson's ratio ν, plane-strain modulus E/(1−ν²) and factor A_y = p_y/σ_y.
// Same rule as pair_properties(): the deformable body with the smaller A_y σ_y (body 1 on a tie; a rigid flat
// never yields).
#pragma once

#include <algorithm>

#include "epcontact/core/law_setup.hpp"
#include "epcontact/core/material.hpp"

namespace epcontact {

struct YieldingBody {
    bool is_body1 = true;               // material1 (true) or material2
    double yield_stress = 0.0;          // σ_y, Pa
    double poisson_ratio = 0.0;         // ν
    double plane_strain_modulus = 0.0;  // E/(1−ν²), Pa
    double yield_pressure_factor = 0.0; // A_y = p_y/σ_y (the config's override, else 1.295 exp(0.736 ν))
};

// Call after pair_properties(setup, true) has validated the setup.
inline YieldingBody yielding_body(const LawSetup& setup) {
    auto of = [&](const Material& m, bool is_body1) {
        return YieldingBody{is_body1, m.yield_stress, m.poisson_ratio, 1.0 / plane_strain_compliance(m),
                            yield_pressure_factor_of(setup, m)};
    };
    const YieldingBody first = of(setup.material1, true);
    if (setup.second_body != SecondBody::sphere) return first;
    const YieldingBody second = of(setup.material2, false);
    return second.yield_pressure_factor * second.yield_stress < first.yield_pressure_factor * first.yield_stress
               ? second
               : first;
}

// How far the contact of a pair is an indentation of the yielding body rather than its flattening, ι in [0, 1):
// ι = h R_s/(R_s + R_o), h = 1 − p_s/p_o, with p = A_y σ_y the yield pressures of the yielding body s and of the
// other body o, and R their radii (radius_ratio = R1/R2 of material1 over material2). [Our rule, docs/physics.md
// "Pairs".] A body that does not yield, or yields much later (h → 1), keeps its own curvature, so the yielding body
// is pressed into a surface curved like the other body: 1/R_o out of 1/R* = 1/R_s + 1/R_o is the share ι. Two
// equal yield pressures flatten each other symmetrically (a plane contact, h = 0), and a rigid flat has R_o = ∞:
// both are the sphere-on-flat problem, ι = 0.
inline double indentation_share(const LawSetup& setup, double radius_ratio) {
    if (setup.second_body != SecondBody::sphere) return 0.0;
    const YieldingBody s = yielding_body(setup);
    const Material& other = s.is_body1 ? setup.material2 : setup.material1;
    const double contrast =
        1.0 - (s.yield_pressure_factor * s.yield_stress) / (yield_pressure_factor_of(setup, other) * other.yield_stress);
    // R_s/(R_s + R_o) from R1/R2 = radius_ratio
    const double share = s.is_body1 ? radius_ratio / (1.0 + radius_ratio) : 1.0 / (1.0 + radius_ratio);
    return std::max(contrast, 0.0) * share;
}

}  // namespace epcontact
