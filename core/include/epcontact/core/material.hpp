// Materials and the effective properties of a contact pair, in one place for every law.
// Conventions (effective modulus and radius, the contact yield pressure) as docs/physics.md states them.
#pragma once

#include <cmath>

namespace epcontact {

struct Material {
    double youngs_modulus = 0.0; // E, Pa
    double poisson_ratio = 0.0;  // ν
    double yield_stress = 0.0;   // σ_y, Pa
};

enum class SecondBody : int { sphere = 1, rigid_flat = 2 };

// A_y(ν) in p_y = A_y σ_y: the Jackson & Green (2005) fit C(ν) = 1.295 exp(0.736 ν) of the Hertz central pressure
// at first von Mises yield (≈ 1.61 at ν = 0.3). Project default for every law, so that laws agree on δ_y.
inline double default_yield_pressure_factor(double poisson_ratio) { return 1.295 * std::exp(0.736 * poisson_ratio); }

// (1 − ν²)/E: one body's share of 1/E*.
inline double plane_strain_compliance(const Material& m) {
    return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
}

// 1/E* = (1−ν1²)/E1 + (1−ν2²)/E2; a rigid flat contributes nothing.
inline double effective_modulus(const Material& first, SecondBody second_body, const Material& second) {
    double compliance = plane_strain_compliance(first);
    if (second_body == SecondBody::sphere) compliance += plane_strain_compliance(second);
    return 1.0 / compliance;
}

// 1/R* = 1/R1 + 1/R2.
inline double effective_radius(double radius1, double radius2) { return radius1 * radius2 / (radius1 + radius2); }

// m* = m1 m2 / (m1 + m2).
inline double effective_mass(double mass1, double mass2) { return mass1 * mass2 / (mass1 + mass2); }

// δ_y = R* (π p_y / (2E*))², Rathbone et al. (2015) Eq. 2: the overlap at which the Hertz central pressure
// p0 = 2E* a/(π R*) reaches p_y. Laws store the factor (π p_y/(2E*))² and scale it by each contact's R*.
inline double yield_overlap_per_radius(double effective_modulus, double yield_pressure) {
    const double ratio = M_PI * yield_pressure / (2.0 * effective_modulus);
    return ratio * ratio;
}

// F_y / R*² = (4/3) E* (δ_y/R*)^{3/2}: the Hertz force at δ_y (Eq. 2), per R*², from yield_overlap_per_radius.
inline double yield_force_per_radius_squared(double effective_modulus, double yield_ratio) {
    return (4.0 / 3.0) * effective_modulus * yield_ratio * std::sqrt(yield_ratio);
}

}  // namespace epcontact
