// The validated C++ view of a law's configuration (the C ABI's epc_law_config), and the pair properties every
// law derives from it: E* and the contact yield pressure p_y.
#pragma once

#include <array>
#include <cstdint>

#include "epcontact/core/effects/effects.hpp"
#include "epcontact/core/material.hpp"

namespace epcontact {

// A law's stable id: the C ABI's EPC_LAW_* number, declared by each law as its `id` (laws.hpp lists the laws).
enum class LawId : std::int32_t {};

constexpr int max_law_parameters = 8;

struct LawSetup {
    LawId law{1};  // EPC_LAW_HERTZ
    SecondBody second_body = SecondBody::rigid_flat;
    Material material1;
    Material material2;
    double yield_pressure_factor = 0.0; // A_y override; 0 = default_yield_pressure_factor(ν)
    int parameter_count = 0;
    std::array<double, max_law_parameters> parameters{};
    EffectSetup effects;
};

struct PairProperties {
    double effective_modulus = 0.0; // E*, Pa
    double yield_pressure = 0.0;    // p_y, Pa (0 for a law that does not yield)
};

// Checks the materials and the override (throws Error naming the field and value). `yields` says whether the law
// needs σ_y > 0; elastic laws only need it finite.
void validate_setup(const LawSetup& setup, bool yields);

// G*: 1/G* = (2−ν1)/G1 + (2−ν2)/G2 with G = E/(2(1+ν)); a rigid flat contributes nothing.
double effective_shear_modulus(const LawSetup& setup);

// A_y of one body of the pair: the setup's override where it gives one, else the default of the body's own ν.
inline double yield_pressure_factor_of(const LawSetup& setup, const Material& m) {
    return setup.yield_pressure_factor > 0.0 ? setup.yield_pressure_factor : default_yield_pressure_factor(m.poisson_ratio);
}

// E* from both bodies; p_y = A_y σ_y of the body that yields first (the smaller A_y σ_y of the deformable ones).
PairProperties pair_properties(const LawSetup& setup, bool yields);

}  // namespace epcontact
