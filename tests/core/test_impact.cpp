// Sphere–wall normal impact integrated with velocity Verlet against Thornton's closed-form restitution
// (docs/physics.md "thornton", derived by energy balance): with x = (δ_max − δ_y)/δ_y,
// (V_i/V_y)² = 1 + 2.5x + (15/8)x² and e² = (1 + 1.5x)² / (√(1+x) (V_i/V_y)²).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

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
    // Large-V_i asymptote e ≈ 1.185 (V_y/V_i)^{1/4} (docs/physics.md "thornton").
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

// An impact that cannot end stops after a bounded amount of work: the library reports the steps it took in its
// EPC_ERR_NO_CONVERGENCE message, and they are checked against the documented caps (100 contact times of the
// longer time scale, never more than 10^7 steps); a given step finer than contact time / 10^6 is refused before any
// step is taken. The bound is on work counted by the library, not on wall-clock time (which valgrind stretches).
namespace {

struct StepReport {
    long long steps = 0;
    double step = 0, contact_times = 0, time_scale = 0;
};

// "... had not ended after N steps of DT s (X contact times of T s)"
StepReport parse_step_report(const std::string& message) {
    StepReport r;
    const auto at = message.find("had not ended after ");
    EXPECT_NE(at, std::string::npos) << message;
    if (at == std::string::npos) return r;
    const int n = std::sscanf(message.c_str() + at, "had not ended after %lld steps of %lg s (%lg contact times of %lg s)",
                              &r.steps, &r.step, &r.contact_times, &r.time_scale);
    EXPECT_EQ(n, 4) << message;
    return r;
}

constexpr long long absolute_step_cap = 10000000;  // docs/bad_input.md, EPC_ERR_NO_CONVERGENCE
constexpr double contact_time_cap = 100.0;

void expect_bounded_work(const StepReport& r) {
    EXPECT_GT(r.steps, 0);
    EXPECT_LE(r.steps, absolute_step_cap);
    // The steps span at most 100 contact times, rounded up to a whole step (and never fewer than 1000 steps).
    const double span = static_cast<double>(r.steps) * r.step;
    EXPECT_LE(span, std::max(contact_time_cap * r.time_scale + r.step, 1000 * r.step) * (1 + 1e-12));
}

}  // namespace

TEST_F(Impact, ImpactsThatCannotEndStopAfterBoundedWork) {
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
    EXPECT_EQ(epc_normal_impact(damped.get(), R, mass, 1.0, 0.0, &r), EPC_ERR_NO_CONVERGENCE) << epc_last_error();
    const StepReport overdamped = parse_step_report(epc_last_error());
    expect_bounded_work(overdamped);
    // At the automatic step (the shorter time scale / 2000), 100 of the longer: for Hertz the two scales are the
    // contact time t_H = 2.94 δ_max/v (Johnson 1985, Sect. 11.4) and π√(m*/k) = π√(8/15) δ_max/v, with the stiffness
    // k = (15/8) m* v²/δ_max² at the Hertz maximum (from ½ m* v² = (2/5) k_H δ_max^{5/2}), so the impact stops after
    // 100 · 2000 · 2.94/(π√(8/15)) ≈ 2.56·10^5 steps.
    EXPECT_GE(overdamped.contact_times, contact_time_cap * (1 - 1e-9));  // rounded up to a whole step
    EXPECT_LE(overdamped.contact_times, contact_time_cap + 1.001 * overdamped.step / overdamped.time_scale);
    const double expected_steps = contact_time_cap * 2000 * 2.94 / (M_PI * std::sqrt(8.0 / 15.0));
    EXPECT_NEAR(static_cast<double>(overdamped.steps), expected_steps, 0.01 * expected_steps);
    // A velocity so small that the force underflows: the contact never pushes back.
    EXPECT_EQ(epc_normal_impact(law.get(), R, mass, 1e-300, 0.0, &r), EPC_ERR_NO_CONVERGENCE) << epc_last_error();
    expect_bounded_work(parse_step_report(epc_last_error()));
    EXPECT_EQ(r.restitution, -7.0);
    EXPECT_EQ(r.steps, 0);
    // A step finer than contact time / 1e6 is refused up front, naming the step, and leaves the result untouched;
    // 1e5 steps per contact time still run, and report the steps they took.
    const epc_impact_result automatic = impact(0.5 * vy);  // contact time / 2000
    const double dt = automatic.time_step;
    EXPECT_EQ(epc_normal_impact(law.get(), R, mass, 0.5 * vy, dt / 1000, &r), EPC_ERR_INVALID_ARGUMENT)
        << epc_last_error();
    EXPECT_NE(std::string(epc_last_error()).find("time_step = "), std::string::npos) << epc_last_error();
    EXPECT_EQ(r.steps, 0);
    const epc_impact_result fine = impact(0.5 * vy, dt / 50);
    EXPECT_NEAR(fine.restitution, 1.0, 1e-4);
    // The contact lasts the same time at both steps: 50 times the steps, within a step or two.
    EXPECT_NEAR(static_cast<double>(fine.steps), 50.0 * static_cast<double>(automatic.steps), 100.0);
    EXPECT_NEAR(fine.contact_time, fine.steps * fine.time_step, 1e-9 * fine.contact_time);
}

// A head-on impact has no tangential or rolling motion: friction and rolling resistance act on forces and torques
// that stay zero, never on the normal force, so a law created with them (and damping) gives the impact of the law
// with damping alone, to the bit.
TEST_F(Impact, TangentialAndRollingEffectsLeaveAHeadOnImpactUnchanged) {
    auto run = [&](std::int32_t effects, std::int32_t rolling_model) {
        epc_law_config c = ref::config(EPC_LAW_THORNTON, pair);
        c.effects = effects;
        c.restitution = 0.7;
        c.friction_coefficient = 0.4;
        c.rolling_model = rolling_model;
        c.rolling_friction = 0.05;
        const ref::LawPtr made = ref::make_law(c);
        epc_impact_result r{};
        r.struct_size = sizeof r;
        EXPECT_EQ(epc_normal_impact(made.get(), R, mass, 5 * vy, 0.0, &r), EPC_OK) << epc_last_error();
        return r;
    };
    const epc_impact_result damped = run(EPC_EFFECT_DAMPING, 0);  // rolling_model is read only with EPC_EFFECT_ROLLING
    EXPECT_GT(damped.steps, 100);
    EXPECT_LT(damped.restitution, thornton_restitution(5.0));  // damping on top of Thornton's plastic loss
    for (const std::int32_t model : {EPC_ROLLING_CONSTANT_TORQUE, EPC_ROLLING_EPSD}) {
        const epc_impact_result all =
            run(EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING, model);
        EXPECT_EQ(all.restitution, damped.restitution);
        EXPECT_EQ(all.max_overlap, damped.max_overlap);
        EXPECT_EQ(all.max_force, damped.max_force);
        EXPECT_EQ(all.steps, damped.steps);
    }
}
