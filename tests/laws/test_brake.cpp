// brake (Brake-type law) against its stated construction: Hertz to δ_y, a cubic Hermite matching force and slope
// at δ_y and δ_p, the fully plastic line F = 2π R* H δ with H = 2.8 σ_y from δ_p = 110 R*(π K H/(2E*))², and
// Thornton-form unloading with R_un = 4E* a_m³/(3F_m) on the regime's contact radius.
#include <gtest/gtest.h>

#include <cmath>

#include "law_reference.hpp"

namespace {

using namespace lawref;

struct BrakeCase : ::testing::Test {
    Pair pair = steel_on_flat();
    double R = 5e-3;
    double Es = effective_modulus(pair);
    double py = yield_pressure(pair);
    double dy = yield_overlap(Es, py, R);
    double Fy = hertz_force(Es, R, dy);
    double H = 2.8 * pair.b1.sy;
    double K = 0.454 + 0.41 * pair.b1.nu;
    double dp = 110 * R * std::pow(M_PI * K * H / (2 * Es), 2);
    LawPtr law = make_law(EPC_LAW_BRAKE, pair);

    // The Hermite segment, written here from the basis (h00, h10, h01, h11) in physical units.
    double hermite(double d) const {
        const double L = dp - dy, t = (d - dy) / L;
        const double f0 = Fy, m0 = 1.5 * Fy / dy, f1 = 2 * M_PI * R * H * dp, m1 = 2 * M_PI * R * H;
        return (2 * t * t * t - 3 * t * t + 1) * f0 + (t * t * t - 2 * t * t + t) * L * m0 + (-2 * t * t * t + 3 * t * t) * f1 +
               (t * t * t - t * t) * L * m1;
    }
};

}  // namespace

TEST_F(BrakeCase, PlasticOnsetIsTiedToTheHardness) {
    EXPECT_NEAR(dp / dy, 110.1, 0.1); // ≈ 110 because K·2.8 ≈ A_y at ν = 0.3
    EXPECT_GT(dp, 9 * std::pow(H / py, 2) * dy); // the fully plastic line is below Hertz there
}

TEST_F(BrakeCase, FourRegimesOnLoading) {
    for (double x : {0.3, 1.0}) {
        const Sample v = virgin(law.get(), R, x * dy);
        EXPECT_NEAR(v.force, hertz_force(Es, R, x * dy), 1e-12 * v.force);
        EXPECT_EQ(v.branch, EPC_BRANCH_ELASTIC);
    }
    for (double d : {2 * dy, 20 * dy, 0.5 * (dy + dp), 0.99 * dp}) {
        const Sample v = virgin(law.get(), R, d);
        EXPECT_NEAR(v.force, hermite(d), 1e-11 * v.force) << d / dy;
        EXPECT_EQ(v.branch, EPC_BRANCH_PLASTIC);
        // The contact area coefficient a²/(R*δ) runs linearly from 1 at δ_y to 2 at δ_p.
        EXPECT_NEAR(v.radius * v.radius / (R * d), 1 + (d - dy) / (dp - dy), 1e-12) << d / dy;
    }
    for (double d : {dp, 2 * dp, 50 * dp}) {
        if (d > R) continue;
        const Sample v = virgin(law.get(), R, d);
        EXPECT_NEAR(v.force, 2 * M_PI * R * H * d, 1e-11 * v.force); // H π a², a² = 2R*δ
        EXPECT_NEAR(v.stiffness, 2 * M_PI * R * H, 1e-9 * v.stiffness);
        EXPECT_NEAR(v.radius, std::sqrt(2 * R * d), 1e-12 * v.radius);
    }
}

TEST_F(BrakeCase, ForceAndSlopeMatchAtBothEndsOfTheHermiteSegment) {
    for (double d : {dy, dp}) {
        const Sample below = virgin(law.get(), R, d * (1 - 1e-12)), above = virgin(law.get(), R, d * (1 + 1e-12));
        EXPECT_LE(relative_jump(below.force, above.force), 1e-9) << d / dy;
        EXPECT_LE(relative_jump(below.stiffness, above.stiffness), 1e-8) << d / dy;
    }
    EXPECT_NEAR(virgin(law.get(), R, dy * (1 + 1e-12)).stiffness, 1.5 * Fy / dy, 1e-8 * Fy / dy);
}

TEST_F(BrakeCase, UnloadingIsThorntonsFormOnTheRegimesContactRadius) {
    for (double x : {5.0, 60.0, 300.0}) {
        const double dmax = x * dy;
        const double area = dmax >= dp ? 2.0 : 1 + (dmax - dy) / (dp - dy); // a_m²/(R* δ_m)
        const double am = std::sqrt(area * R * dmax);
        auto c = make_contact(law.get(), R);
        const double fmax = force_at(c.get(), dmax);
        const double r_un = 4 * Es * am * am * am / (3 * fmax), dmin = dmax - 3 * fmax / (4 * Es * am);
        ASSERT_GT(dmin, 0.0);
        const double probe = dmin + 0.4 * (dmax - dmin);
        const Sample s = update(c.get(), probe);
        EXPECT_NEAR(s.force, hertz_force(Es, r_un, probe - dmin), 1e-10 * fmax) << x;
        EXPECT_NEAR(s.radius, std::sqrt(r_un * (probe - dmin)), 1e-10 * am) << x;
        EXPECT_EQ(s.branch, EPC_BRANCH_UNLOADING);
        EXPECT_EQ(force_at(c.get(), dmin * (1 - 1e-9)), 0.0);
        EXPECT_GT(force_at(c.get(), dmin * (1 + 1e-9)), 0.0);
    }
}

TEST_F(BrakeCase, ElasticMaximumUnloadsAlongHertz) {
    auto c = make_contact(law.get(), R);
    force_at(c.get(), 0.8 * dy);
    const Sample s = update(c.get(), 0.3 * dy);
    EXPECT_NEAR(s.force, hertz_force(Es, R, 0.3 * dy), 1e-12 * s.force);
    EXPECT_EQ(s.branch, EPC_BRANCH_ELASTIC);
}

TEST_F(BrakeCase, ParametersChangeHardnessAndOnset) {
    auto custom = make_law(EPC_LAW_BRAKE, pair, {3.0, 200.0});
    const double H3 = 3.0 * pair.b1.sy, dp200 = 200 * dy;
    const double d = 1.5 * dp200;
    EXPECT_NEAR(virgin(custom.get(), R, d).force, 2 * M_PI * R * H3 * d, 1e-11 * 2 * M_PI * R * H3 * d);
    // parameter 1 alone (parameter 0 = 0 keeps the default hardness)
    auto onset_only = make_law(EPC_LAW_BRAKE, pair, {0.0, 200.0});
    EXPECT_NEAR(virgin(onset_only.get(), R, d).force, 2 * M_PI * R * H * d, 1e-11 * 2 * M_PI * R * H * d);
}

TEST(BrakeParameters, RejectsAnOnsetWhereThePlasticLineIsAboveHertz) {
    EXPECT_EQ(create_status(EPC_LAW_BRAKE, steel_on_flat(), {0.0, 20.0}), EPC_ERR_INVALID_ARGUMENT);
    const std::string message = epc_last_error();
    EXPECT_NE(message.find("plastic_onset_ratio"), std::string::npos) << message;
    EXPECT_NE(message.find("= 20"), std::string::npos) << message;
    EXPECT_EQ(create_status(EPC_LAW_BRAKE, steel_on_flat(), {-2.8}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("hardness_ratio"), std::string::npos) << epc_last_error();
}
