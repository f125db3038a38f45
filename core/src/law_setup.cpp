#include "epcontact/core/law_setup.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "epcontact/core/error.hpp"
#include "epcontact/core/input_bounds.hpp"

namespace epcontact {

namespace {

void validate_material(const std::string& prefix, const Material& m, bool yields) {
    require_positive(prefix + ".youngs_modulus", m.youngs_modulus);
    // Magnitude bounds (input_bounds.hpp says why: δ_y/R* and F_y stay normal, forces finite, for every law).
    bounds::require_in_range(prefix + ".youngs_modulus", m.youngs_modulus, bounds::min_modulus, bounds::max_modulus, "Pa");
    // ν = 0.5 (incompressible) makes several fitted relations singular, hence [0, 0.5).
    if (!(std::isfinite(m.poisson_ratio) && m.poisson_ratio >= 0.0 && m.poisson_ratio < 0.5))
        fail(Status::invalid_argument,
             prefix + ".poisson_ratio = " + format_value(m.poisson_ratio) + ": must be in [0, 0.5)");
    if (yields)
        require_positive(prefix + ".yield_stress", m.yield_stress);
    else
        require_non_negative(prefix + ".yield_stress", m.yield_stress);
    // 0 (a law that does not yield) or the moduli's range: the linear laws size their default stiffness from it.
    if (m.yield_stress != 0.0)
        bounds::require_in_range(prefix + ".yield_stress", m.yield_stress, bounds::min_modulus, bounds::max_modulus, "Pa");
}

// Finite, >= 0 and <= limit.
void require_at_most(const std::string& name, double value, double limit) {
    require_non_negative(name, value);
    if (value > limit)
        fail(Status::invalid_argument, name + " = " + format_value(value) + ": must be <= " + format_value(limit));
}

}  // namespace

void validate_setup(const LawSetup& setup, bool yields) {
    if (setup.second_body != SecondBody::sphere && setup.second_body != SecondBody::rigid_flat)
        fail(Status::invalid_argument, "second_body = " + std::to_string(static_cast<int>(setup.second_body)) +
                                           ": must be EPC_BODY_SPHERE (1) or EPC_BODY_RIGID_FLAT (2)");
    validate_material("material1", setup.material1, yields);
    if (setup.second_body == SecondBody::sphere) validate_material("material2", setup.material2, yields);
    // A_y is about 1.3–1.9 for real materials (von Mises first yield); [0.1, 10] leaves room for fitted values while
    // keeping the laws' fits (Jackson–Green, Kogut–Etsion junctions) inside the range where they are defined.
    const double a = setup.yield_pressure_factor;
    if (!(std::isfinite(a) && (a == 0.0 || (a >= 0.1 && a <= 10.0))))
        fail(Status::invalid_argument,
             "yield_pressure_factor = " + format_value(a) + ": must be 0 (project default) or in [0.1, 10]");
    if (setup.parameter_count < 0 || setup.parameter_count > max_law_parameters)
        fail(Status::invalid_argument, "parameter_count = " + std::to_string(setup.parameter_count) +
                                           ": must be in [0, " + std::to_string(max_law_parameters) + "]");
    for (int k = 0; k < setup.parameter_count; ++k)
        require_finite("parameters[" + std::to_string(k) + "]", setup.parameters[k]);
    const EffectSetup& e = setup.effects;
    if (e.effects & ~all_effects)
        fail(Status::unsupported, "effects = " + std::to_string(e.effects) + ": unknown effect bits (known: damping 1, "
                                  "tangential 2, rolling 4, adhesion 8)");
    if ((e.effects & damping) && !(std::isfinite(e.restitution) && e.restitution > 0.0 && e.restitution <= 1.0))
        fail(Status::invalid_argument, "restitution = " + format_value(e.restitution) + ": must be in (0, 1]");
    // Upper bounds: beyond them products such as μ F_n overflow; no real contact comes near them.
    if (e.effects & tangential) require_at_most("friction_coefficient", e.friction_coefficient, 1e3);
    if (e.effects & rolling) {
        require_at_most("rolling_friction", e.rolling_friction, 1e3);
        if (e.rolling_model != rolling_constant_torque && e.rolling_model != rolling_epsd)
            fail(Status::invalid_argument, "rolling_model = " + std::to_string(e.rolling_model) +
                                               ": must be EPC_ROLLING_CONSTANT_TORQUE (1) or EPC_ROLLING_EPSD (2)");
    }
    // A surface energy without the adhesion effect would be silently ignored: an error, on every interface.
    if (!(e.effects & adhesion) && e.surface_energy != 0.0)
        fail(Status::invalid_argument, "surface_energy = " + format_value(e.surface_energy) +
                                           ": given without the adhesion effect (EPC_EFFECT_ADHESION, Python/Fortran "
                                           "effects \"adhesion\"); choose the effect or leave surface_energy 0");
    if ((e.effects & adhesion) &&
        !(std::isfinite(e.surface_energy) && e.surface_energy >= min_surface_energy && e.surface_energy <= max_surface_energy))
        fail(Status::invalid_argument, "surface_energy = " + format_value(e.surface_energy) + ": must be in [" +
                                           format_value(min_surface_energy) + ", " + format_value(max_surface_energy) +
                                           "] J/m^2 for adhesion");
    // The model, like the surface energy, is refused rather than ignored without the effect.
    if (!(e.effects & adhesion) && e.adhesion_model != adhesion_default)
        fail(Status::invalid_argument, "adhesion_model = " + std::to_string(e.adhesion_model) +
                                           ": given without the adhesion effect (EPC_EFFECT_ADHESION); choose the "
                                           "effect or leave adhesion_model 0");
    if (e.adhesion_model != adhesion_default && e.adhesion_model != adhesion_jkr && e.adhesion_model != adhesion_dmt)
        fail(Status::invalid_argument, "adhesion_model = " + std::to_string(e.adhesion_model) +
                                           ": must be 0 (the default, JKR), EPC_ADHESION_JKR (1) or EPC_ADHESION_DMT (2)");
}

double effective_shear_modulus(const LawSetup& setup) {
    auto compliance = [](const Material& m) {
        const double shear_modulus = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
        return (2.0 - m.poisson_ratio) / shear_modulus;
    };
    double c = compliance(setup.material1);
    if (setup.second_body == SecondBody::sphere) c += compliance(setup.material2);
    return 1.0 / c;
}

PairProperties pair_properties(const LawSetup& setup, bool yields) {
    validate_setup(setup, yields);
    PairProperties pair;
    pair.effective_modulus = effective_modulus(setup.material1, setup.second_body, setup.material2);
    if (!yields) return pair;
    auto contact_yield_pressure = [&](const Material& m) { return yield_pressure_factor_of(setup, m) * m.yield_stress; };
    pair.yield_pressure = contact_yield_pressure(setup.material1);
    if (setup.second_body == SecondBody::sphere)
        pair.yield_pressure = std::min(pair.yield_pressure, contact_yield_pressure(setup.material2));
    // A yield pressure so high that δ_y exceeds the law's range would make the law Hertz in all but name; it is
    // allowed (the law stays correct), but E*/p_y must be a finite positive number.
    require_positive("effective_modulus / yield_pressure", pair.effective_modulus / pair.yield_pressure);
    return pair;
}

}  // namespace epcontact
