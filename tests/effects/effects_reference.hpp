// Helpers for the effects tests: laws with effects, and one update with all inputs.
#pragma once

#include <array>

#include "reference.hpp"

namespace ref {

inline LawPtr make_law_with(int32_t law, const Pair& pair, int32_t effects, double restitution, double mu,
                            double mu_r = 0.0, int32_t rolling_model = EPC_ROLLING_EPSD) {
    epc_law_config c = config(law, pair);
    c.effects = effects;
    c.restitution = restitution;
    c.friction_coefficient = mu;
    c.rolling_friction = mu_r;
    c.rolling_model = rolling_model;
    epc_law* handle = nullptr;
    EXPECT_EQ(epc_law_create(&c, &handle), EPC_OK) << epc_last_error();
    return LawPtr(handle);
}

struct Step {
    double overlap = 0, rate = 0;
    std::array<double, 3> normal{0, 0, 1}, slide{0, 0, 0}, roll{0, 0, 0};
};

inline epc_contact_output update(epc_contact* c, const Step& s) {
    epc_contact_input in{};
    in.struct_size = sizeof in;
    in.overlap = s.overlap;
    in.overlap_rate = s.rate;
    for (int k = 0; k < 3; ++k) {
        in.normal[k] = s.normal[k];
        in.tangential_increment[k] = s.slide[k];
        in.rotation_increment[k] = s.roll[k];
    }
    epc_contact_output out{};
    out.struct_size = sizeof out;
    EXPECT_EQ(epc_contact_update_effects(c, &in, &out), EPC_OK) << epc_last_error();
    return out;
}

// G* for identical materials on a rigid flat: 1/G* = (2−ν)/G, G = E/(2(1+ν)).
inline double shear_modulus_on_flat(double E, double nu) { return (E / (2 * (1 + nu))) / (2 - nu); }

}  // namespace ref
