// Viscous damping from a restitution target: a Hertz impact must come back with the target restitution.
// The reference is the target itself: for Hertz with F_d ∝ √(S_n m*) δ̇ the restitution does not depend on the
// impact velocity (Antypov & Elliott 2011), and the β(e) relation is built so that it equals e.
#include <gtest/gtest.h>

#include <cmath>

#include "effects_reference.hpp"

TEST(Damping, HertzImpactReproducesTheRestitutionTargetWithinOnePercent) {
    const ref::Pair pair = ref::steel_on_flat();
    const double R = 5e-3, mass = 7850 * 4.0 / 3.0 * M_PI * R * R * R;
    for (double target : {0.3, 0.5, 0.7, 0.9, 0.99}) {
        auto law = ref::make_law_with(EPC_LAW_HERTZ, pair, EPC_EFFECT_DAMPING, target, 0.0);
        for (double v : {0.01, 1.0}) {
            epc_impact_result r{};
            r.struct_size = sizeof r;
            ASSERT_EQ(epc_normal_impact(law.get(), R, mass, v, 0.0, &r), EPC_OK) << epc_last_error();
            EXPECT_NEAR(r.restitution, target, 0.01 * target) << "e = " << target << ", v = " << v;
        }
    }
}

TEST(Damping, RestitutionOneIsUndamped) {
    const double R = 1e-3;
    auto law = ref::make_law_with(EPC_LAW_HERTZ, ref::steel_on_flat(), EPC_EFFECT_DAMPING, 1.0, 0.0);
    auto contact = ref::make_contact(law.get(), R, 1e-3);
    ref::Step s;
    s.overlap = 1e-6;
    s.rate = 5.0;
    EXPECT_NEAR(ref::update(contact.get(), s).force,
                ref::hertz_force(ref::steel_on_flat().effective_modulus(), R, 1e-6), 1e-9);
}

TEST(Damping, LimitedDampingNeverPullsTheBodiesTogether) {
    epc_law_config c = ref::config(EPC_LAW_THORNTON, ref::steel_on_flat());
    c.effects = EPC_EFFECT_DAMPING;
    c.restitution = 0.1;
    c.limit_damping = 1;
    epc_law* raw = nullptr;
    ASSERT_EQ(epc_law_create(&c, &raw), EPC_OK);
    ref::LawPtr law(raw);
    auto contact = ref::make_contact(law.get(), 1e-3, 1e-3);
    ref::Step s;
    s.overlap = 1e-7;
    s.rate = -100.0;  // separating fast
    EXPECT_EQ(ref::update(contact.get(), s).force, 0.0);
    // Without the limit, the same step pulls: −2√(5/6) β √(S_n m*) |dδ/dt| exceeds the elastic force.
    auto free_law = ref::make_law_with(EPC_LAW_THORNTON, ref::steel_on_flat(), EPC_EFFECT_DAMPING, 0.1, 0.0);
    auto free_contact = ref::make_contact(free_law.get(), 1e-3, 1e-3);
    EXPECT_LT(ref::update(free_contact.get(), s).force, 0.0);
    c.limit_damping = 2;
    EXPECT_EQ(epc_law_create(&c, &raw), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("limit_damping = 2"), std::string::npos);
}

TEST(Damping, NeedsAMass) {
    auto law = ref::make_law_with(EPC_LAW_HERTZ, ref::steel_on_flat(), EPC_EFFECT_DAMPING, 0.5, 0.0);
    auto contact = ref::make_contact(law.get(), 1e-3, 0.0);
    epc_contact_input in{};
    in.struct_size = sizeof in;
    in.overlap = 1e-7;
    epc_contact_output out{};
    out.struct_size = sizeof out;
    EXPECT_EQ(epc_contact_update_effects(contact.get(), &in, &out), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("effective_mass"), std::string::npos);
}
