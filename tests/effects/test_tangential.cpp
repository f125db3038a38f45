// Mindlin no-slip tangential spring with the Coulomb limit: closed forms of the incremental law.
#include <gtest/gtest.h>

#include <cmath>

#include "effects_reference.hpp"

namespace {

struct Tangential : ::testing::Test {
    ref::Pair pair = ref::steel_on_flat();
    double R = 5e-3, mu = 0.4;
    double Es = pair.effective_modulus(), Gs = ref::shear_modulus_on_flat(210e9, 0.3);
    ref::LawPtr law = ref::make_law_with(EPC_LAW_HERTZ, pair, EPC_EFFECT_TANGENTIAL, 1.0, mu);
    ref::ContactPtr contact = ref::make_contact(law.get(), R);
    double overlap = 1e-6;
    double a = std::sqrt(R * overlap);
    double normal_force = ref::hertz_force(Es, R, overlap);

    epc_contact_output slide(double dx, double dy = 0) {
        ref::Step s;
        s.overlap = overlap;
        s.slide = {dx, dy, 0};
        return ref::update(contact.get(), s);
    }
};

}  // namespace

TEST_F(Tangential, StickingSpringIsEightGStarA) {
    const double dx = 1e-9;
    const epc_contact_output out = slide(dx);
    EXPECT_NEAR(out.tangential_force[0], -8 * Gs * a * dx, 1e-12 * 8 * Gs * a * dx);
    EXPECT_EQ(out.tangential_force[2], 0.0);
    EXPECT_NEAR(out.force, normal_force, 1e-12 * normal_force);
}

TEST_F(Tangential, GrossSlidingGivesMuTimesTheNormalForce) {
    epc_contact_output out{};
    for (int i = 0; i < 100; ++i) out = slide(1e-7, 5e-8);
    const double magnitude = std::hypot(out.tangential_force[0], out.tangential_force[1]);
    EXPECT_NEAR(magnitude, mu * normal_force, 1e-12 * mu * normal_force);
    // ... and it opposes the sliding direction.
    EXPECT_LT(out.tangential_force[0], 0.0);
    EXPECT_NEAR(out.tangential_force[1] / out.tangential_force[0], 0.5, 1e-9);
}

TEST_F(Tangential, ReversalBelowSlipReturnsToZero) {
    for (int i = 0; i < 10; ++i) slide(1e-9);
    epc_contact_output out{};
    for (int i = 0; i < 10; ++i) out = slide(-1e-9);
    EXPECT_NEAR(out.tangential_force[0], 0.0, 1e-12 * mu * normal_force);
}

TEST_F(Tangential, HistoryRotatesWithTheContactFrame) {
    const epc_contact_output before = slide(2e-9);
    const double magnitude = std::fabs(before.tangential_force[0]);
    // Tilt the normal by 30° about y: the stored force must stay tangent and keep its magnitude.
    ref::Step s;
    s.overlap = overlap;
    s.normal = {std::sin(M_PI / 6), 0, std::cos(M_PI / 6)};
    const epc_contact_output after = ref::update(contact.get(), s);
    const double f[3] = {after.tangential_force[0], after.tangential_force[1], after.tangential_force[2]};
    EXPECT_NEAR(f[0] * s.normal[0] + f[2] * s.normal[2], 0.0, 1e-12 * magnitude);
    EXPECT_NEAR(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]), magnitude, 1e-12 * magnitude);
}

TEST_F(Tangential, ShrinkingContactScalesTheStoredForce) {
    const epc_contact_output before = slide(2e-9);
    overlap = 0.25e-6;  // a halves
    const epc_contact_output after = slide(0.0);
    EXPECT_NEAR(after.tangential_force[0], 0.5 * before.tangential_force[0], 1e-12 * std::fabs(before.tangential_force[0]));
}

TEST_F(Tangential, SeparationForgetsTheTangentialForce) {
    slide(2e-9);
    overlap = -1e-9;
    EXPECT_EQ(slide(0.0).tangential_force[0], 0.0);
    overlap = 1e-6;
    EXPECT_NEAR(slide(1e-9).tangential_force[0], -8 * Gs * a * 1e-9, 1e-20);
}

TEST(TangentialPlastic, UsesTheCurrentContactRadiusOfTheNormalLaw) {
    const ref::Pair pair = ref::steel_on_flat();
    const double R = 5e-3;
    auto law = ref::make_law_with(EPC_LAW_THORNTON, pair, EPC_EFFECT_TANGENTIAL, 1.0, 10.0);
    auto contact = ref::make_contact(law.get(), R);
    ref::Step s;
    s.overlap = 30 * ref::yield_overlap(pair.effective_modulus(), pair.yield_pressure(), R);
    s.slide = {1e-10, 0, 0};
    const epc_contact_output out = ref::update(contact.get(), s);
    EXPECT_NEAR(out.tangential_force[0], -8 * ref::shear_modulus_on_flat(210e9, 0.3) * out.contact_radius * 1e-10,
                1e-9 * std::fabs(out.tangential_force[0]));
    EXPECT_NEAR(out.contact_radius, std::sqrt(R * s.overlap), 1e-12 * out.contact_radius);  // a_max² = R* δ_max
}
