#include "epcontact/core/laws.hpp"

#include <cmath>

namespace epcontact {

AnyLaw make_law(const LawSetup& setup) {
    AnyLaw law;
    law.id = setup.law;
    law.setup = setup;
    with_law(setup.law, [&](auto tag) {
        using Law = decltype(tag);
        if (setup.parameter_count > static_cast<int>(Law::parameter_specs.size()))
            fail(Status::invalid_argument, std::string("parameter_count = ") + std::to_string(setup.parameter_count) +
                                               ": law " + Law::name + " takes at most " +
                                               std::to_string(Law::parameter_specs.size()) + " parameters");
        // a non-finite parameter is refused with the parameter's name (the generic check only knows its slot)
        for (int k = 0; k < setup.parameter_count; ++k)
            if (!std::isfinite(setup.parameters[k]))
                fail_parameter(Law::name, k, Law::parameter_specs[k].name, setup.parameters[k], "must be finite");
        law.parameters = Law::make(setup);
    });
    const EffectSetup& e = setup.effects;
    law.effects = e.effects;
    law.rolling_model = (e.effects & rolling) ? e.rolling_model : rolling_none;
    if (e.effects & damping) {
        law.effect_parameters.damping_factor = damping_factor_from_restitution(e.restitution);
        law.effect_parameters.limit_damping = e.limit_damping;
    }
    if (e.effects & tangential) {
        law.effect_parameters.friction_coefficient = e.friction_coefficient;
        law.effect_parameters.effective_shear_modulus = effective_shear_modulus(setup);
    }
    if (e.effects & rolling) law.effect_parameters.rolling_friction = e.rolling_friction;
    if (e.effects & adhesion) {
        law.effect_parameters.work_of_adhesion = 2.0 * e.surface_energy; // Dupré, w = 2Γ
        law.effect_parameters.dmt = e.adhesion_model == adhesion_dmt;
    }
    return law;
}

}  // namespace epcontact
