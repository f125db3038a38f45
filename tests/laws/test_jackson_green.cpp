// jackson_green against the source formulas of Jackson & Green (2005) and the two unloading laws, evaluated here
// in the fit's own variables (a deformable sphere on a rigid flat), and against the law header's stated mapping
// and junction at 1.9 δ_c.
#include <gtest/gtest.h>

#include <cmath>

#include "law_reference.hpp"

namespace {

using namespace lawref;

struct SteelOnFlat : ::testing::Test {
    Pair pair = steel_on_flat();
    double R = 5e-3;
    double Es = effective_modulus(pair);
    // The fit's sphere is the steel sphere itself: R, E' = E/(1−ν²) = E*, σ_y, C(ν).
    JacksonGreenSphere jg{R, Es, pair.b1.sy, yield_factor(pair.b1.nu)};
    double dc = jg.critical();
    LawPtr law = make_law(EPC_LAW_JACKSON_GREEN, pair);
};

}  // namespace

TEST_F(SteelOnFlat, CriticalInterferenceIsTheProjectYieldOverlap) {
    const epc_law_scales s = scales(law.get(), R);
    EXPECT_NEAR(s.yield_overlap, dc, 1e-13 * dc);
    EXPECT_NEAR(s.yield_force, jg.critical_force(), 1e-12 * s.yield_force);
}

TEST_F(SteelOnFlat, HertzBelowTheCriticalInterferenceAndUpTo1_9) {
    for (double x : {0.1, 0.5, 1.0, 1.5, 1.9}) {
        const Sample v = virgin(law.get(), R, x * dc);
        EXPECT_NEAR(v.force, hertz_force(Es, R, x * dc), 1e-12 * v.force) << x;
        EXPECT_EQ(v.branch, x <= 1.0 ? EPC_BRANCH_ELASTIC : EPC_BRANCH_PLASTIC) << x;
    }
}

TEST_F(SteelOnFlat, NormalisedForceMatchesTheFitAwayFromTheJunction) {
    // P/P_c from the source formula at δ/δ_c = 3, 10, 30, 100, 1000.
    for (double x : {3.0, 10.0, 30.0, 100.0, 1000.0}) {
        const double expected = jg.fit(x);
        EXPECT_NEAR(virgin(law.get(), R, x * dc).force / jg.critical_force(), expected, 1e-11 * expected) << x;
    }
    // At δ/δ_c = 10 the fit is 18 % below Hertz (P/P_c = 10^{3/2} = 31.6).
    EXPECT_NEAR(jg.fit(10.0) / std::pow(10.0, 1.5), 0.818, 0.002);
}

TEST_F(SteelOnFlat, ContactRadiusIsJacksonGreensFit) {
    for (double x : {0.5, 1.9, 10.0, 300.0}) {
        const double expected = x <= 1.9 ? std::sqrt(R * x * dc) : jg.contact_radius(x * dc);
        EXPECT_NEAR(virgin(law.get(), R, x * dc).radius, expected, 1e-12 * expected) << x;
    }
}

TEST_F(SteelOnFlat, UpwardJumpAt1_9IsReplacedByTheCrossing) {
    // For steel the fit starts 0.47 % above Hertz at 1.9: Hertz continues to where the two cross.
    const double jump = jg.fit(1.9) / std::pow(1.9, 1.5) - 1;
    EXPECT_NEAR(jump, 0.0047, 2e-4);
    double lo = 1.9, hi = 3.0; // the fit crosses Hertz from above once (their ratio decreases)
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (jg.fit(mid) > std::pow(mid, 1.5) ? lo : hi) = mid;
    }
    EXPECT_NEAR(lo, 2.006, 1e-3);
    const double before = 0.999 * lo, after = 1.001 * lo;
    EXPECT_NEAR(virgin(law.get(), R, before * dc).force, hertz_force(Es, R, before * dc), 1e-12 * hertz_force(Es, R, before * dc));
    EXPECT_NEAR(virgin(law.get(), R, after * dc).force / jg.critical_force(), jg.fit(after), 1e-11 * jg.fit(after));
    const double f_below = virgin(law.get(), R, std::nextafter(lo * dc, 0.0)).force;
    const double f_above = virgin(law.get(), R, std::nextafter(lo * dc, 1.0)).force;
    EXPECT_LE(relative_jump(f_below, f_above), 1e-9);
}

TEST(JacksonGreenJunction, DownwardJumpIsBlendedOverAShortWindow) {
    // ν = 0.45: the fit starts below Hertz at 1.9; outside [1.9, 1.9·1.25] both curves are as published.
    const Pair pair{{200e9, 0.45, 0.8e9}, true, {0, 0, 0}};
    const double R = 2e-3, Es = effective_modulus(pair);
    const JacksonGreenSphere jg{R, Es, pair.b1.sy, yield_factor(0.45)};
    const double dc = jg.critical();
    ASSERT_LT(jg.fit(1.9), std::pow(1.9, 1.5));
    auto law = make_law(EPC_LAW_JACKSON_GREEN, pair);
    EXPECT_NEAR(virgin(law.get(), R, 1.9 * dc).force, hertz_force(Es, R, 1.9 * dc), 1e-12 * hertz_force(Es, R, 1.9 * dc));
    for (double x : {2.38, 3.0, 20.0})
        EXPECT_NEAR(virgin(law.get(), R, x * dc).force / jg.critical_force(), jg.fit(x), 1e-11 * jg.fit(x)) << x;
    // Inside the window the force lies between the two curves.
    const double mid = 2.1, f = virgin(law.get(), R, mid * dc).force / jg.critical_force();
    EXPECT_LT(f, std::pow(mid, 1.5));
    EXPECT_GT(f, jg.fit(mid));
}

TEST(JacksonGreenMapping, IdenticalSpheresAreTwoHalvesOnTheSymmetryPlane) {
    // Each sphere (radius 2R*, E' = E/(1−ν²) = 2E*) presses the symmetry plane with half the approach.
    const Body steel{210e9, 0.3, 1e9};
    const Pair pair = identical(steel);
    const double R1 = 5e-3, Rs = R1 / 2;
    const JacksonGreenSphere half{R1, steel.E / (1 - steel.nu * steel.nu), steel.sy, yield_factor(steel.nu)};
    auto law = make_law(EPC_LAW_JACKSON_GREEN, pair);
    for (double ws : {1.0, 10.0, 100.0}) {
        const double total_overlap = 2 * ws * half.critical();
        const double expected = ws <= 1.9 ? hertz_force(half.Ep, half.R, total_overlap / 2) : half.critical_force() * half.fit(ws);
        EXPECT_NEAR(virgin(law.get(), Rs, total_overlap).force, expected, 1e-11 * expected) << ws;
    }
}

TEST_F(SteelOnFlat, JacksonChusoipinGreenUnloading) {
    for (double x : {1.5, 10.0, 100.0}) {
        auto c = make_contact(law.get(), R);
        const double dmax = x * dc;
        const double fmax = force_at(c.get(), dmax);
        const double dres = jcg_residual(dmax, dc);
        ASSERT_GT(dres, 0.0);
        // Hertz-shaped: F = F_m ((δ − δ_res)/(δ_m − δ_res))^{3/2}, i.e. Hertz on R_p from force continuity.
        const double Rp = std::pow(3 * fmax / (4 * Es), 2) / std::pow(dmax - dres, 3);
        const double mid = 0.5 * (dres + dmax);
        EXPECT_NEAR(force_at(c.get(), mid), hertz_force(Es, Rp, mid - dres), 1e-10 * fmax) << x;
        EXPECT_GT(force_at(c.get(), dres * (1 + 1e-9)), 0.0);
        EXPECT_EQ(force_at(c.get(), dres * (1 - 1e-9)), 0.0);
        int32_t branch;
        epc_contact_branch(c.get(), &branch);
        EXPECT_EQ(branch, EPC_BRANCH_SEPARATED);
    }
}

TEST_F(SteelOnFlat, BelowTheCriticalInterferenceUnloadingIsHertz) {
    auto c = make_contact(law.get(), R);
    force_at(c.get(), 0.9 * dc);
    const Sample s = update(c.get(), 0.4 * dc);
    EXPECT_NEAR(s.force, hertz_force(Es, R, 0.4 * dc), 1e-12 * s.force);
    EXPECT_EQ(s.branch, EPC_BRANCH_ELASTIC);
}

TEST(JacksonGreenUnloading, JacksonChusoipinGreenResidualIsHeldBeyond1000) {
    // E/σ_y = 10^5 reaches δ/δ_c = 3000 well inside the overlap range.
    const Pair pair{{100e9, 0.3, 1e6}, true, {0, 0, 0}};
    const double R = 1e-3, Es = effective_modulus(pair), dc = yield_overlap(Es, yield_pressure(pair), R);
    auto law = make_law(EPC_LAW_JACKSON_GREEN, pair);
    auto c = make_contact(law.get(), R);
    const double dmax = 3000 * dc;
    force_at(c.get(), dmax);
    const double dres = dmax / 1000 * jcg_residual(1000 * dc, dc) / dc;
    EXPECT_GT(force_at(c.get(), dres * (1 + 1e-9)), 0.0);
    EXPECT_EQ(force_at(c.get(), dres * (1 - 1e-9)), 0.0);
}

TEST_F(SteelOnFlat, EtsionKligermanKadinUnloadingOption) {
    auto ekk = make_law(EPC_LAW_JACKSON_GREEN, pair, {1});
    for (double x : {2.0, 10.0, 100.0}) {
        auto c = make_contact(ekk.get(), R);
        const double dmax = x * dc;
        const double fmax = force_at(c.get(), dmax);
        const double dres = ekk_residual_ratio(x) * dmax, n = ekk_exponent(x);
        ASSERT_GE(n, 1.5 * (1 - ekk_residual_ratio(x))); // outside the stability correction
        const double probe = dres + 0.3 * (dmax - dres);
        EXPECT_NEAR(force_at(c.get(), probe), fmax * std::pow(0.3, n), 1e-10 * fmax) << x;
        EXPECT_EQ(force_at(c.get(), dres * (1 - 1e-9)), 0.0);
    }
}

TEST_F(SteelOnFlat, EtsionExponentIsRaisedWhereThePublishedOneWouldCreateEnergy) {
    // At δ_m/δ_c = 1.1 the published n is below (3/2)(1 − δ_res/δ_m): the law uses that bound instead.
    auto ekk = make_law(EPC_LAW_JACKSON_GREEN, pair, {1});
    const double x = 1.1, rho = ekk_residual_ratio(x);
    ASSERT_LT(ekk_exponent(x), 1.5 * (1 - rho));
    auto c = make_contact(ekk.get(), R);
    const double dmax = x * dc, fmax = force_at(c.get(), dmax), dres = rho * dmax;
    const double probe = dres + 0.5 * (dmax - dres);
    EXPECT_NEAR(force_at(c.get(), probe), fmax * std::pow(0.5, 1.5 * (1 - rho)), 1e-10 * fmax);
    // And the unloading curve is below the loading (Hertz) curve there.
    EXPECT_LE(force_at(c.get(), 0.999 * dmax), hertz_force(Es, R, 0.999 * dmax));
}

TEST(JacksonGreenParameters, UnloadingModelMustBe0Or1) {
    for (double bad : {2.0, -1.0, 0.5}) {
        EXPECT_EQ(create_status(EPC_LAW_JACKSON_GREEN, steel_on_flat(), {bad}), EPC_ERR_INVALID_ARGUMENT) << bad;
        EXPECT_NE(std::string(epc_last_error()).find("unloading_model"), std::string::npos) << epc_last_error();
    }
    EXPECT_EQ(create_status(EPC_LAW_JACKSON_GREEN, steel_on_flat(), {2.0}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("= 2"), std::string::npos) << epc_last_error();
    const char* name = nullptr;
    ASSERT_EQ(epc_law_parameter_name(EPC_LAW_JACKSON_GREEN, 0, &name), EPC_OK);
    EXPECT_STREQ(name, "unloading_model");
    EXPECT_EQ(epc_law_parameter_name(EPC_LAW_JACKSON_GREEN, 1, &name), EPC_ERR_INVALID_ARGUMENT);
}
