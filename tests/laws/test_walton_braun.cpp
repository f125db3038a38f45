// walton_braun: linear loading K_L, unloading K_U = K_L/e² from δ_res = δ_max(1 − e²); a normal impact rebounds with
// e = √(K_L/K_U) (a DEM-level check through epc_normal_impact).
#include <gtest/gtest.h>

#include <cmath>

#include "law_reference.hpp"

namespace {

using namespace lawref;

struct WaltonBraunCase : ::testing::Test {
    Pair pair = steel_on_flat();
    double R = 5e-3;
    double Es = effective_modulus(pair);
    double dy = yield_overlap(Es, yield_pressure(pair), R);
    double KL = hertz_force(Es, R, dy) / dy; // default: the Hertz secant at δ_y
};

}  // namespace

TEST_F(WaltonBraunCase, DefaultStiffnessIsTheHertzSecantAtYield) {
    auto law = make_law(EPC_LAW_WALTON_BRAUN, pair);
    EXPECT_NEAR(KL, 2 * M_PI / 3 * yield_pressure(pair) * R, 1e-12 * KL); // (2π/3) p_y R*
    for (double d : {0.1 * dy, dy, 30 * dy}) {
        const Sample v = virgin(law.get(), R, d);
        EXPECT_NEAR(v.force, KL * d, 1e-12 * KL * d);
        EXPECT_NEAR(v.stiffness, KL, 1e-12 * KL);
        EXPECT_EQ(v.branch, EPC_BRANCH_PLASTIC);
    }
    // It scales with R*: twice the radius, twice the stiffness.
    EXPECT_NEAR(virgin(law.get(), 2 * R, dy).force, 2 * KL * dy, 1e-12 * KL * dy);
}

TEST_F(WaltonBraunCase, UnloadsWithKLOverESquaredFromTheResidualOverlap) {
    for (double e : {0.3, 0.7, 0.95}) {
        auto law = make_law(EPC_LAW_WALTON_BRAUN, pair, {0.0, e});
        auto c = make_contact(law.get(), R);
        const double dmax = 10 * dy;
        force_at(c.get(), dmax);
        const double KU = KL / (e * e), dres = dmax * (1 - e * e);
        const double probe = 0.5 * (dres + dmax);
        const Sample s = update(c.get(), probe);
        EXPECT_NEAR(s.force, KU * (probe - dres), 1e-10 * KL * dmax) << e;
        EXPECT_NEAR(s.stiffness, KU, 1e-10 * KU);
        EXPECT_EQ(s.branch, EPC_BRANCH_UNLOADING);
        EXPECT_EQ(force_at(c.get(), dres * (1 - 1e-9)), 0.0);
        // Re-loading retraces the line, then the virgin line resumes.
        EXPECT_NEAR(force_at(c.get(), probe), s.force, 1e-12 * s.force);
        EXPECT_NEAR(force_at(c.get(), 1.2 * dmax), KL * 1.2 * dmax, 1e-12 * KL * dmax);
    }
}

TEST_F(WaltonBraunCase, DefaultRestitutionIsRootTwoThirds) {
    auto law = make_law(EPC_LAW_WALTON_BRAUN, pair);
    auto c = make_contact(law.get(), R);
    const double dmax = 4 * dy;
    force_at(c.get(), dmax);
    EXPECT_EQ(force_at(c.get(), dmax * (1 - 2.0 / 3.0) * (1 - 1e-9)), 0.0); // δ_res = δ_max (1 − e²), e² = 2/3
    EXPECT_GT(force_at(c.get(), dmax * (1 - 2.0 / 3.0) * (1 + 1e-9)), 0.0);
}

TEST_F(WaltonBraunCase, ImpactReboundsWithTheTargetRestitution) {
    const double e = 0.6, KLgiven = 2e6, m = 1e-3, v = 0.5;
    auto law = make_law(EPC_LAW_WALTON_BRAUN, pair, {KLgiven, e});
    const double KU = KLgiven / (e * e);
    const double period_loading = M_PI * std::sqrt(m / KLgiven);
    epc_impact_result r{};
    r.struct_size = sizeof r;
    ASSERT_EQ(epc_normal_impact(law.get(), R, m, v, period_loading / 20000, &r), EPC_OK) << epc_last_error();
    EXPECT_NEAR(r.restitution, std::sqrt(KLgiven / KU), 2e-4);
    EXPECT_NEAR(r.max_overlap, v * std::sqrt(m / KLgiven), 1e-4 * r.max_overlap);
    EXPECT_NEAR(r.max_force, v * std::sqrt(m * KLgiven), 1e-4 * r.max_force);
    // Two quarter periods: loading on K_L, unloading on K_U.
    const double duration = 0.5 * M_PI * (std::sqrt(m / KLgiven) + std::sqrt(m / KU));
    EXPECT_NEAR(r.contact_time, duration, 1e-3 * duration);
    // The same at another speed: e does not depend on the impact velocity.
    ASSERT_EQ(epc_normal_impact(law.get(), R, m, 5 * v, period_loading / 20000, &r), EPC_OK);
    EXPECT_NEAR(r.restitution, e, 2e-4);
}

TEST_F(WaltonBraunCase, GivenStiffnessIsTheSameForEveryContactAndNeedsNoYieldStress) {
    const Pair elastic{{70e9, 0.22, 0.0}, true, {0, 0, 0}};
    auto law = make_law(EPC_LAW_WALTON_BRAUN, elastic, {1e6});
    EXPECT_NEAR(virgin(law.get(), 1e-3, 1e-6).force, 1.0, 1e-12);
    EXPECT_NEAR(virgin(law.get(), 1e-1, 1e-6).force, 1.0, 1e-12);
}

TEST(WaltonBraunParameters, BadValuesAreRejectedByName) {
    const Pair elastic{{70e9, 0.22, 0.0}, true, {0, 0, 0}};
    EXPECT_EQ(create_status(EPC_LAW_WALTON_BRAUN, elastic, {}), EPC_ERR_INVALID_ARGUMENT);
    std::string message = epc_last_error();
    EXPECT_NE(message.find("loading_stiffness_N_per_m"), std::string::npos) << message;
    EXPECT_NE(message.find("yield_stress = 0"), std::string::npos) << message;
    EXPECT_EQ(create_status(EPC_LAW_WALTON_BRAUN, steel_on_flat(), {-5.0}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("loading_stiffness_N_per_m) = -5"), std::string::npos) << epc_last_error();
    for (double e : {1.5, -0.2}) {
        EXPECT_EQ(create_status(EPC_LAW_WALTON_BRAUN, steel_on_flat(), {0.0, e}), EPC_ERR_INVALID_ARGUMENT) << e;
        EXPECT_NE(std::string(epc_last_error()).find("restitution"), std::string::npos) << epc_last_error();
    }
    EXPECT_EQ(create_status(EPC_LAW_WALTON_BRAUN, steel_on_flat(), {0.0, 0.5, 1.0}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("at most 2"), std::string::npos) << epc_last_error();
}
