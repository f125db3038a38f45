// Sphere–wall normal impact integrated with velocity Verlet against Thornton's closed-form restitution
// (spec "Thornton (1997)", derived by energy balance): with x = (δ_max − δ_y)/δ_y,
// (V_i/V_y)² = 1 + 2.5x + (15/8)x² and e² = (1 + 1.5x)² / (√(1+x) (V_i/V_y)²).
#include <gtest/gtest.h>

#include <cmath>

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
