// Thornton (1997) against its published formulas (docs/physics.md "thornton"): continuity at δ_y and at the turning point, the residual overlap,
// re-loading back onto the virgin curve, and the energy of closed cycles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference.hpp"

namespace {

struct ThorntonCase : ::testing::Test {
    ref::Pair pair = ref::steel_on_flat();
    double R = 5e-3;
    double Es = pair.effective_modulus();
    double py = pair.yield_pressure();
    double dy = ref::yield_overlap(Es, py, R);
    ref::LawPtr law = ref::make_law(EPC_LAW_THORNTON, pair);
    ref::ContactPtr contact = ref::make_contact(law.get(), R);
};

double relative_jump(double a, double b) { return std::fabs(a - b) / std::fmax(std::fabs(a), std::fabs(b)); }

}  // namespace

TEST_F(ThorntonCase, ScalesMatchEquation2) {
    epc_law_scales s{};
    s.struct_size = sizeof s;
    ASSERT_EQ(epc_law_scales_get(law.get(), R, &s), EPC_OK);
    EXPECT_NEAR(s.yield_overlap, dy, 1e-14 * dy);
    EXPECT_NEAR(s.yield_pressure, 1.295 * std::exp(0.736 * 0.3) * 1e9, 1e-6);
    EXPECT_NEAR(s.yield_force, ref::hertz_force(Es, R, dy), 1e-13 * s.yield_force);
    // F_y = π³ R*² p_y³ / (6 E*²), docs/physics.md "Yield" (derived).
    EXPECT_NEAR(s.yield_force, std::pow(M_PI, 3) * R * R * py * py * py / (6 * Es * Es), 1e-12 * s.yield_force);
}

TEST_F(ThorntonCase, LoadingIsHertzThenThePlasticLine) {
    for (double ratio : {0.1, 0.5, 0.999, 1.001, 2.0, 10.0, 100.0}) {
        auto fresh = ref::make_contact(law.get(), R);
        const double d = ratio * dy;
        EXPECT_NEAR(ref::force_at(fresh.get(), d), ref::thornton_loading(Es, py, R, d),
                    1e-13 * ref::thornton_loading(Es, py, R, d)) << ratio;
    }
}

TEST_F(ThorntonCase, ForceIsContinuousAtYield) {
    const double below = ref::force_at(contact.get(), dy);
    const double above = ref::force_at(contact.get(), std::nextafter(dy, 1.0));
    EXPECT_LE(relative_jump(below, above), 1e-12);
    int32_t branch;
    epc_contact_branch(contact.get(), &branch);
    EXPECT_EQ(branch, EPC_BRANCH_PLASTIC);
}

TEST_F(ThorntonCase, ForceIsContinuousAtTheTurningPoint) {
    for (double ratio : {0.5, 1.0, 1.5, 7.0, 80.0}) {
        auto c = ref::make_contact(law.get(), R);
        const double dmax = ratio * dy;
        const double fmax = ref::force_at(c.get(), dmax);
        const double just_below = ref::force_at(c.get(), std::nextafter(dmax, 0.0));
        EXPECT_LE(relative_jump(fmax, just_below), 1e-12) << ratio;
    }
}

TEST_F(ThorntonCase, UnloadingEndsAtTheSpecsResidualOverlap) {
    for (double ratio : {1.5, 5.0, 50.0}) {
        auto c = ref::make_contact(law.get(), R);
        const double dmax = ratio * dy;
        const double fmax = ref::force_at(c.get(), dmax);
        const double dmin = ref::thornton_residual_overlap(Es, R, dmax, fmax);
        ASSERT_GT(dmin, 0.0);
        EXPECT_GT(ref::force_at(c.get(), dmin * (1 + 1e-9)), 0.0);
        EXPECT_EQ(ref::force_at(c.get(), dmin * (1 - 1e-9)), 0.0);
        int32_t branch;
        epc_contact_branch(c.get(), &branch);
        EXPECT_EQ(branch, EPC_BRANCH_SEPARATED);
        // Mid-way, the unloading curve is Hertz on R_un measured from δ_min.
        const double k = 4.0 / 3.0 * Es * std::sqrt(R);
        const double r_un = R * k * std::pow(dmax, 1.5) / fmax;
        const double mid = 0.5 * (dmin + dmax);
        EXPECT_NEAR(ref::force_at(c.get(), mid), ref::hertz_force(Es, r_un, mid - dmin), 1e-10 * fmax);
    }
}

TEST_F(ThorntonCase, ElasticContactUnloadsAlongHertz) {
    const double dmax = 0.8 * dy;
    ref::force_at(contact.get(), dmax);
    EXPECT_NEAR(ref::force_at(contact.get(), 0.3 * dy), ref::hertz_force(Es, R, 0.3 * dy), 1e-13 * ref::hertz_force(Es, R, 0.3 * dy));
    int32_t branch;
    epc_contact_branch(contact.get(), &branch);
    EXPECT_EQ(branch, EPC_BRANCH_ELASTIC);
}

TEST_F(ThorntonCase, ReloadingFollowsTheUnloadingCurveThenRejoinsTheVirginCurve) {
    const double dmax = 20 * dy;
    const double fmax = ref::force_at(contact.get(), dmax);
    const double dmin = ref::thornton_residual_overlap(Es, R, dmax, fmax);
    const double probe = dmin + 0.6 * (dmax - dmin);
    const double on_unloading = ref::force_at(contact.get(), probe);
    ref::force_at(contact.get(), dmin + 0.1 * (dmax - dmin));
    EXPECT_EQ(ref::force_at(contact.get(), probe), on_unloading);  // elastic: same curve both ways
    EXPECT_LE(relative_jump(ref::force_at(contact.get(), std::nextafter(dmax, 0.0)), fmax), 1e-12);
    const double beyond = 1.3 * dmax;
    EXPECT_NEAR(ref::force_at(contact.get(), beyond), ref::thornton_loading(Es, py, R, beyond),
                1e-13 * ref::thornton_loading(Es, py, R, beyond));
}

TEST_F(ThorntonCase, FullCycleDissipatesExactlyTheAreaBetweenCurves) {
    // W_load = (2/5) k δ_y^{5/2} + F_y (δ_max − δ_y) + ½ π p_y R* (δ_max − δ_y)²; W_unload = (2/5) k_un (δ_max − δ_min)^{5/2}.
    const double dmax = 30 * dy;
    const int n = 200000;
    double work = 0, previous_force = 0, previous_overlap = 0;
    auto step_to = [&](double d) {
        const double f = ref::force_at(contact.get(), d);
        work += 0.5 * (f + previous_force) * (d - previous_overlap);
        previous_force = f;
        previous_overlap = d;
    };
    for (int i = 1; i <= n; ++i) step_to(dmax * i / n);
    for (int i = n - 1; i >= 0; --i) step_to(dmax * i / n);
    const double k = 4.0 / 3.0 * Es * std::sqrt(R), fy = ref::hertz_force(Es, R, dy);
    const double fmax = ref::thornton_loading(Es, py, R, dmax);
    const double dmin = ref::thornton_residual_overlap(Es, R, dmax, fmax);
    const double r_un = R * k * std::pow(dmax, 1.5) / fmax;
    const double expected = 0.4 * k * std::pow(dy, 2.5) + fy * (dmax - dy) + 0.5 * M_PI * py * R * std::pow(dmax - dy, 2) -
                            0.4 * 4.0 / 3.0 * Es * std::sqrt(r_un) * std::pow(dmax - dmin, 2.5);
    EXPECT_GT(work, 0.0);
    EXPECT_NEAR(work, expected, 1e-4 * expected);
}

TEST_F(ThorntonCase, RandomClosedCyclesNeverCreateEnergy) {
    // Random turning points, each leg walked in fine steps so that the trapezoid rule follows the real path
    // (a chord across a branch switch would not). The net work of a cycle that ends where it started is the
    // dissipated energy: never negative.
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        auto c = ref::make_contact(law.get(), R);
        double work = 0, loading_work = 0, f0 = 0, d0 = 0;
        auto leg_to = [&](double target) {
            const int substeps = 400;
            const double start = d0;
            for (int k = 1; k <= substeps; ++k) {
                const double d = start + (target - start) * k / substeps;
                const double f = ref::force_at(c.get(), d);
                const double dw = 0.5 * (f + f0) * (d - d0);
                work += dw;
                if (dw > 0) loading_work += dw;
                f0 = f;
                d0 = d;
            }
        };
        for (int leg = 0; leg < 30; ++leg) leg_to(60 * dy * u(rng) * u(rng));
        leg_to(0.0);
        EXPECT_GE(work, -1e-6 * loading_work) << trial;
    }
}

TEST(ThorntonPairs, SofterSphereSetsTheYieldPressure) {
    const ref::Pair pair{210e9, 0.3, 1e9, false, 70e9, 0.33, 0.3e9};
    auto law = ref::make_law(EPC_LAW_THORNTON, pair);
    epc_law_scales s{};
    s.struct_size = sizeof s;
    ASSERT_EQ(epc_law_scales_get(law.get(), 1e-3, &s), EPC_OK);
    EXPECT_NEAR(s.yield_pressure, 1.295 * std::exp(0.736 * 0.33) * 0.3e9, 1e-3);
    EXPECT_NEAR(s.effective_modulus, pair.effective_modulus(), 1e-3);
}
