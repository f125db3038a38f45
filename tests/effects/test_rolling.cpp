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

// A stored vector almost along the new normal is turned into the tangent plane with its magnitude kept, then
// capped: (5e-18, 0, 1e300) with n = z becomes (1e300, 0, 0) and then the limit along +x. The rescale ratio
// |stored| / |projected| = 2e317 overflows, so scaling the projection by it gave Inf·0 = NaN (found by the fuzzer; the same
// rotation serves the tangential spring).
TEST(Rolling, StoredVectorAlongTheNormalTurnsIntoThePlaneWithoutOverflow) {
    const ref::Pair pair = ref::steel_on_flat();
    const double R = 5e-3, mu = 0.3, mu_r = 0.1, overlap = 1e-6;
    const double fn = ref::hertz_force(pair.effective_modulus(), R, overlap);
    const double stored[3] = {5e-18, 0.0, 1e300};
    ref::Step s;
    s.overlap = overlap;  // normal z, no slide and no roll: only the rotation and the cap act

    auto rolling_law = ref::make_law_with(EPC_LAW_HERTZ, pair, EPC_EFFECT_ROLLING, 1.0, 0.0, mu_r, EPC_ROLLING_EPSD);
    auto rolling = ref::make_contact(rolling_law.get(), R);
    ASSERT_EQ(epc_contact_set_state(rolling.get(), stored, 3), EPC_OK) << epc_last_error();
    const epc_contact_output torque = ref::update(rolling.get(), s);
    EXPECT_NEAR(torque.rolling_torque[0], mu_r * R * fn, 1e-12 * mu_r * R * fn);
    EXPECT_EQ(torque.rolling_torque[1], 0.0);
    EXPECT_EQ(torque.rolling_torque[2], 0.0);

    auto tangential_law = ref::make_law_with(EPC_LAW_HERTZ, pair, EPC_EFFECT_TANGENTIAL, 1.0, mu);
    auto tangential = ref::make_contact(tangential_law.get(), R);
    const double stored_force[4] = {stored[0], stored[1], stored[2], 0.0};  // no previous contact radius
    ASSERT_EQ(epc_contact_set_state(tangential.get(), stored_force, 4), EPC_OK) << epc_last_error();
    const epc_contact_output force = ref::update(tangential.get(), s);
    EXPECT_NEAR(force.tangential_force[0], mu * fn, 1e-12 * mu * fn);
    EXPECT_EQ(force.tangential_force[1], 0.0);
    EXPECT_EQ(force.tangential_force[2], 0.0);
}
