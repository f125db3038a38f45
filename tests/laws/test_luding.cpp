// luding against Luding's closed forms (δ0 = (1 − k1/k2) δ_max, k2 growing with δ_max up to δ*) and the LIGGGHTS
// reading beyond δ* (plastic overlap saturates at φ_f 2R*, elastic k2max line); impacts through epc_normal_impact;
// the opt-in cohesive branch.
#include <gtest/gtest.h>

#include <cmath>

#include "law_reference.hpp"

namespace {

using namespace lawref;

struct LudingCase : ::testing::Test {
    Pair pair = steel_on_flat();
    double R = 1e-3;
    double k1 = 1e6, ratio = 4.0, phi = 0.002;
    double k2max = ratio * k1;
    double dstar = k2max / (k2max - k1) * phi * 2 * R;
    LawPtr law = make_law(EPC_LAW_LUDING, pair, {k1, ratio, 0.0, phi});
};

}  // namespace

TEST_F(LudingCase, BelowDeltaStarUnloadsFromDelta0) {
    for (double frac : {0.1, 0.5, 0.9}) {
        auto c = make_contact(law.get(), R);
        const double dmax = frac * dstar;
        EXPECT_NEAR(force_at(c.get(), dmax), k1 * dmax, 1e-12 * k1 * dmax);
        const double k2 = k1 + (k2max - k1) * dmax / dstar;
        const double d0 = (1 - k1 / k2) * dmax;
        const double probe = 0.5 * (d0 + dmax);
        const Sample s = update(c.get(), probe);
        EXPECT_NEAR(s.force, k2 * (probe - d0), 1e-10 * k1 * dmax) << frac;
        EXPECT_NEAR(s.stiffness, k2, 1e-10 * k2);
        EXPECT_EQ(force_at(c.get(), d0 * (1 - 1e-9)), 0.0);
        EXPECT_GT(force_at(c.get(), d0 * (1 + 1e-9)), 0.0);
    }
}

TEST_F(LudingCase, BeyondDeltaStarThePlasticOverlapSaturates) {
    auto c = make_contact(law.get(), R);
    const double dmax = 3 * dstar;
    const Sample top = update(c.get(), dmax);
    EXPECT_NEAR(top.force, k2max * (dmax - dstar) + k1 * dstar, 1e-12 * top.force); // loading on the k2max line
    EXPECT_NEAR(top.stiffness, k2max, 1e-12 * k2max);
    const double d0 = phi * 2 * R; // (1 − k1/k2max) δ*
    EXPECT_NEAR((1 - k1 / k2max) * dstar, d0, 1e-15);
    EXPECT_EQ(force_at(c.get(), d0 * (1 - 1e-9)), 0.0);
    EXPECT_GT(force_at(c.get(), d0 * (1 + 1e-9)), 0.0);
    // Elastic beyond δ*: unloading retraces the loading line.
    EXPECT_NEAR(force_at(c.get(), 2 * dstar), k2max * (2 * dstar - d0), 1e-10 * top.force);
}

TEST_F(LudingCase, ImpactRestitutionMatchesTheClosedForms) {
    const double m = 2e-4;
    for (double v : {0.2, 1.0, 4.0}) {
        double e_expected, dmax_expected;
        const double ekin = 0.5 * m * v * v;
        if (0.5 * k1 * dstar * dstar >= ekin) {
            dmax_expected = v * std::sqrt(m / k1);
            e_expected = std::sqrt(k1 / (k1 + (k2max - k1) * dmax_expected / dstar));
        } else {
            // ½k1δ*² + k1δ* s + ½k2max s² = E_kin, s = δ_max − δ*; only the loop up to δ* dissipates.
            const double a = 0.5 * k2max, b = k1 * dstar, cc = 0.5 * k1 * dstar * dstar - ekin;
            dmax_expected = dstar + (-b + std::sqrt(b * b - 4 * a * cc)) / (2 * a);
            e_expected = std::sqrt(1 - k1 * dstar * dstar * (1 - k1 / k2max) / (m * v * v));
        }
        epc_impact_result r{};
        r.struct_size = sizeof r;
        const double dt = M_PI * std::sqrt(m / k1) / 20000;
        ASSERT_EQ(epc_normal_impact(law.get(), R, m, v, dt, &r), EPC_OK) << epc_last_error();
        EXPECT_NEAR(r.restitution, e_expected, 2e-4) << v;
        EXPECT_NEAR(r.max_overlap, dmax_expected, 1e-4 * dmax_expected) << v;
    }
}

TEST_F(LudingCase, DefaultsAreDocumented) {
    auto defaults = make_law(EPC_LAW_LUDING, pair);
    const double Es = effective_modulus(pair), dy = yield_overlap(Es, yield_pressure(pair), R);
    const double k1d = hertz_force(Es, R, dy) / dy, k2d = 5 * k1d, ds = k2d / (k2d - k1d) * 0.05 * 2 * R;
    auto c = make_contact(defaults.get(), R);
    const double dmax = 0.5 * ds;
    EXPECT_NEAR(force_at(c.get(), dmax), k1d * dmax, 1e-12 * k1d * dmax);
    const double k2 = k1d + (k2d - k1d) * dmax / ds, d0 = (1 - k1d / k2) * dmax;
    EXPECT_EQ(force_at(c.get(), d0 * (1 - 1e-9)), 0.0);
    EXPECT_GT(force_at(c.get(), d0 * (1 + 1e-9)), 0.0);
}

TEST_F(LudingCase, CohesionIsOptInAndTheOnlyNegativeForce) {
    const double kc_ratio = 0.5, kc = kc_ratio * k1;
    auto sticky = make_law(EPC_LAW_LUDING, pair, {k1, ratio, kc_ratio, phi});
    auto c = make_contact(sticky.get(), R);
    const double dmax = 0.5 * dstar;
    force_at(c.get(), dmax);
    const double k2 = k1 + (k2max - k1) * dmax / dstar, d0 = (1 - k1 / k2) * dmax;
    // Between the floor and δ0 the unloading line continues into tension.
    const double d_floor = k2 * d0 / (k2 + kc); // k2(δ − δ0) = −k_c δ
    const double tensile = 0.5 * (d_floor + d0);
    const Sample t = update(c.get(), tensile);
    EXPECT_NEAR(t.force, k2 * (tensile - d0), 1e-10 * k1 * dmax);
    EXPECT_LT(t.force, 0.0);
    // On the floor F = −k_c δ, and δ_max is reset so that re-loading starts on the line through that point.
    const double on_floor = 0.5 * d_floor;
    const Sample f = update(c.get(), on_floor);
    EXPECT_NEAR(f.force, -kc * on_floor, 1e-10 * kc * on_floor);
    EXPECT_NEAR(f.stiffness, -kc, 1e-12 * kc);
    const double reset = 0.5 * (on_floor + std::sqrt(on_floor * on_floor + 4 * (k1 + kc) * on_floor * dstar / (k2max - k1)));
    int64_t n = 0;
    ASSERT_EQ(epc_law_state_size(sticky.get(), &n), EPC_OK);
    ASSERT_EQ(n, 1);
    EXPECT_NEAR(get_state(sticky.get(), c.get())[0], reset, 1e-12 * reset);
    const double k2r = k1 + (k2max - k1) * reset / dstar, d0r = (1 - k1 / k2r) * reset;
    const double up = 0.5 * (on_floor + reset);
    EXPECT_NEAR(force_at(c.get(), up), k2r * (up - d0r), 1e-10 * k1 * reset);
    // No force without overlap.
    EXPECT_EQ(force_at(c.get(), -1e-9), 0.0);
}

TEST(LudingParameters, BadValuesAreRejectedByName) {
    const Pair p = steel_on_flat();
    EXPECT_EQ(create_status(EPC_LAW_LUDING, p, {1e6, 0.9}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("max_stiffness_ratio"), std::string::npos) << epc_last_error();
    EXPECT_EQ(create_status(EPC_LAW_LUDING, p, {1e6, 4, -0.1}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("cohesion_stiffness_ratio"), std::string::npos) << epc_last_error();
    EXPECT_EQ(create_status(EPC_LAW_LUDING, p, {1e6, 4, 0, -0.01}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("plasticity_depth"), std::string::npos) << epc_last_error();
}
