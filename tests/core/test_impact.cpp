// Sphere–wall normal impact integrated with velocity Verlet against Thornton's closed-form restitution
// (spec "Thornton (1997)", derived by energy balance): with x = (δ_max − δ_y)/δ_y,
// (V_i/V_y)² = 1 + 2.5x + (15/8)x² and e² = (1 + 1.5x)² / (√(1+x) (V_i/V_y)²).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include "reference.hpp"

namespace {

double thornton_restitution(double velocity_ratio) {
    const double v2 = velocity_ratio * velocity_ratio;
    const double x = (-2.5 + std::sqrt(6.25 + 7.5 * (v2 - 1))) / 3.75;
    return std::sqrt((1 + 1.5 * x) * (1 + 1.5 * x) / (std::sqrt(1 + x) * v2));
}

struct Impact : ::testing::Test {
    ref::Pair pair = ref::steel_on_flat();
    double R = 5e-3, density = 7850;
    double mass = density * 4.0 / 3.0 * M_PI * R * R * R;
    double Es = pair.effective_modulus(), py = pair.yield_pressure();
    // V_y from the Hertz energy at δ_y: ½ m V_y² = (2/5) k δ_y^{5/2}  ⇒  V_y² = π⁵ R*³ p_y⁵ / (30 m* E*⁴).
    double vy = std::sqrt(std::pow(M_PI, 5) * R * R * R * std::pow(py, 5) / (30 * mass * std::pow(Es, 4)));
    ref::LawPtr law = ref::make_law(EPC_LAW_THORNTON, pair);

    epc_impact_result impact(double v, double dt = 0.0) {
        epc_impact_result r{};
        r.struct_size = sizeof r;
        EXPECT_EQ(epc_normal_impact(law.get(), R, mass, v, dt, &r), EPC_OK) << epc_last_error();
        return r;
    }
};

}  // namespace

TEST_F(Impact, ClosedFormOracleIsSelfConsistent) {
    EXPECT_NEAR(thornton_restitution(1.0), 1.0, 1e-15);
    // Large-V_i asymptote e ≈ 1.185 (V_y/V_i)^{1/4} (spec).
    EXPECT_NEAR(thornton_restitution(1e6) / (1.185 * std::pow(1e-6, 0.25)), 1.0, 2e-3);
}

TEST_F(Impact, RestitutionMatchesThorntonsClosedForm) {
    for (double ratio : {1.5, 3.0, 10.0, 30.0, 100.0}) {
        const epc_impact_result r = impact(ratio * vy);
        const double expected = thornton_restitution(ratio);
        EXPECT_NEAR(r.restitution, expected, 0.005 * expected) << "V_i/V_y = " << ratio;
        // The maximum overlap follows from the same energy balance: δ_max = δ_y (1 + x).
        const double v2 = ratio * ratio, x = (-2.5 + std::sqrt(6.25 + 7.5 * (v2 - 1))) / 3.75;
        const double dy = ref::yield_overlap(Es, py, R);
        EXPECT_NEAR(r.max_overlap, dy * (1 + x), 0.005 * dy * (1 + x));
    }
}

TEST_F(Impact, ElasticBelowYieldVelocity) {
    for (double ratio : {0.1, 0.5, 0.95}) {
        const epc_impact_result r = impact(ratio * vy);
        EXPECT_NEAR(r.restitution, 1.0, 1e-4) << ratio;
        // Hertz: δ_max = (15 m* v² / (16 E* √R*))^{2/5}.
        const double v = ratio * vy;
        const double dmax = std::pow(15 * mass * v * v / (16 * Es * std::sqrt(R)), 0.4);
        EXPECT_NEAR(r.max_overlap, dmax, 1e-3 * dmax);
    }
}

TEST_F(Impact, HalvingTheTimeStepConvergesTheRestitution) {
    const double v = 10 * vy;
    const double coarse = impact(v).time_step * 20;
    const double e1 = impact(v, coarse).restitution, e2 = impact(v, coarse / 2).restitution,
                 e4 = impact(v, coarse / 4).restitution;
    EXPECT_LT(std::fabs(e4 - e2), std::fabs(e2 - e1) + 1e-12);
    EXPECT_NEAR(e4, thornton_restitution(10.0), 0.005);
}

// K3 (issue 10): impacts that cannot end stop after 100 contact times, in milliseconds, with
// EPC_ERR_NO_CONVERGENCE; a given step finer than contact time / 1e6 is refused up front.
TEST_F(Impact, ImpactsThatCannotEndStopQuickly) {
    auto timed = [](auto&& call) {
        const auto t0 = std::chrono::steady_clock::now();
        const int32_t s = call();
        return std::make_pair(s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    };
    epc_impact_result r{};
    r.struct_size = sizeof r;
    r.restitution = -7;
    // Overdamped: e = 1e-99 creeps back towards δ = 0 without ever separating.
    epc_law_config c = ref::config(EPC_LAW_HERTZ, pair);
    c.effects = EPC_EFFECT_DAMPING;
    c.restitution = 1e-99;
    epc_law* raw = nullptr;
    ASSERT_EQ(epc_law_create(&c, &raw), EPC_OK);
    ref::LawPtr damped(raw);
    auto [s1, t1] = timed([&] { return epc_normal_impact(damped.get(), R, mass, 1.0, 0.0, &r); });
    EXPECT_EQ(s1, EPC_ERR_NO_CONVERGENCE) << epc_last_error();
    EXPECT_NE(std::string(epc_last_error()).find("contact times"), std::string::npos) << epc_last_error();
    EXPECT_LT(t1, 1.0);
    // A velocity so small that the force underflows: the contact never pushes back.
    auto [s2, t2] = timed([&] { return epc_normal_impact(law.get(), R, mass, 1e-300, 0.0, &r); });
    EXPECT_EQ(s2, EPC_ERR_NO_CONVERGENCE) << epc_last_error();
    EXPECT_LT(t2, 1.0);
    EXPECT_EQ(r.restitution, -7.0);
    // A step finer than contact time / 1e6 is refused, naming the step; 1e5 steps per contact time still run.
    const double dt = impact(0.5 * vy).time_step;  // contact time / 2000
    auto [s3, t3] = timed([&] { return epc_normal_impact(law.get(), R, mass, 0.5 * vy, dt / 1000, &r); });
    EXPECT_EQ(s3, EPC_ERR_INVALID_ARGUMENT) << epc_last_error();
    EXPECT_NE(std::string(epc_last_error()).find("time_step = "), std::string::npos) << epc_last_error();
    EXPECT_LT(t3, 0.1);
    EXPECT_NEAR(impact(0.5 * vy, dt / 50).restitution, 1.0, 1e-4);
}
