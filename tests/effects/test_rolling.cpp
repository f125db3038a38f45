// Rolling resistance (Ai et al. 2011): the limit μ_r R* F_n, the EPSD spring k_r = 2.25 k_n μ_r² R*², and the
// constant-torque model.
#include <gtest/gtest.h>

#include <cmath>

#include "effects_reference.hpp"

TEST(Rolling, EpsdSpringThenLimit) {
    const ref::Pair pair = ref::steel_on_flat();
    const double R = 5e-3, mu_r = 0.1, overlap = 1e-6, Es = pair.effective_modulus();
    auto law = ref::make_law_with(EPC_LAW_HERTZ, pair, EPC_EFFECT_ROLLING, 1.0, 0.0, mu_r, EPC_ROLLING_EPSD);
    auto contact = ref::make_contact(law.get(), R);
    const double kn = 2 * Es * std::sqrt(R * overlap), kr = 2.25 * kn * mu_r * mu_r * R * R;
    const double fn = ref::hertz_force(Es, R, overlap), limit = mu_r * R * fn;
    ref::Step s;
    s.overlap = overlap;
    s.roll = {1e-7, 0, 0};
    EXPECT_NEAR(ref::update(contact.get(), s).rolling_torque[0], -kr * 1e-7, 1e-12 * kr * 1e-7);
    s.roll = {1.0, 0, 0};
    EXPECT_NEAR(ref::update(contact.get(), s).rolling_torque[0], -limit, 1e-12 * limit);
    s.roll = {0, 0, 5.0};  // twisting about n is not rolling
    EXPECT_NEAR(ref::update(contact.get(), s).rolling_torque[0], -limit, 1e-12 * limit);
}

TEST(Rolling, ConstantTorqueOpposesRolling) {
    const ref::Pair pair = ref::steel_on_flat();
    const double R = 5e-3, mu_r = 0.05, overlap = 1e-6;
    auto law = ref::make_law_with(EPC_LAW_HERTZ, pair, EPC_EFFECT_ROLLING, 1.0, 0.0, mu_r, EPC_ROLLING_CONSTANT_TORQUE);
    auto contact = ref::make_contact(law.get(), R);
    ref::Step s;
    s.overlap = overlap;
    s.roll = {0, 3e-9, 0};
    const double limit = mu_r * R * ref::hertz_force(pair.effective_modulus(), R, overlap);
    const epc_contact_output out = ref::update(contact.get(), s);
    EXPECT_NEAR(out.rolling_torque[1], -limit, 1e-12 * limit);
    EXPECT_EQ(out.rolling_torque[0], 0.0);
}
