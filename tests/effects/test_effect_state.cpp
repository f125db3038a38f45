// What a left-out effect costs in state: nothing. And the batch path runs the same composite as the handle.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "effects_reference.hpp"

TEST(EffectState, StateHoldsOnlyTheSlotsTheChosenEffectsNeed) {
    const ref::Pair pair = ref::steel_on_flat();
    const struct { int32_t law, effects, rolling; int64_t size; } cases[] = {
        {EPC_LAW_HERTZ, 0, EPC_ROLLING_EPSD, 0},
        {EPC_LAW_HERTZ, EPC_EFFECT_DAMPING, EPC_ROLLING_EPSD, 0},
        {EPC_LAW_THORNTON, 0, EPC_ROLLING_EPSD, 2},
        {EPC_LAW_THORNTON, EPC_EFFECT_TANGENTIAL, EPC_ROLLING_EPSD, 2 + 4},
        {EPC_LAW_THORNTON, EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING, EPC_ROLLING_EPSD, 2 + 4 + 3},
        {EPC_LAW_THORNTON, EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING, EPC_ROLLING_CONSTANT_TORQUE, 2 + 4},
    };
    for (const auto& k : cases) {
        auto law = ref::make_law_with(k.law, pair, k.effects, 0.5, 0.3, 0.1, k.rolling);
        int64_t size = -1;
        ASSERT_EQ(epc_law_state_size(law.get(), &size), EPC_OK);
        EXPECT_EQ(size, k.size) << k.law << " " << k.effects;
    }
}

TEST(EffectState, SlotNamesAndSwapSigns) {
    auto law = ref::make_law_with(EPC_LAW_THORNTON, ref::steel_on_flat(), EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING,
                                  1.0, 0.3, 0.1, EPC_ROLLING_EPSD);
    const char* expected[] = {"max_overlap_m", "max_force_N", "tangential_force_x_N", "tangential_force_y_N",
                              "tangential_force_z_N", "previous_contact_radius_m", "rolling_torque_x_N_m",
                              "rolling_torque_y_N_m", "rolling_torque_z_N_m"};
    const int signs[] = {1, 1, -1, -1, -1, 1, -1, -1, -1};
    for (int k = 0; k < 9; ++k) {
        const char* name = nullptr;
        int32_t sign = 0;
        ASSERT_EQ(epc_law_state_slot_name(law.get(), k, &name), EPC_OK);
        ASSERT_EQ(epc_law_state_slot_swap_sign(law.get(), k, &sign), EPC_OK);
        EXPECT_STREQ(name, expected[k]);
        EXPECT_EQ(sign, signs[k]) << k;
    }
    int32_t sign;
    EXPECT_EQ(epc_law_state_slot_swap_sign(law.get(), 9, &sign), EPC_ERR_INVALID_ARGUMENT);
}

TEST(EffectState, PlainUpdateRefusesALawWithEffects) {
    auto law = ref::make_law_with(EPC_LAW_HERTZ, ref::steel_on_flat(), EPC_EFFECT_TANGENTIAL, 1.0, 0.3);
    auto contact = ref::make_contact(law.get(), 1e-3);
    double f = 0;
    EXPECT_EQ(epc_contact_update(contact.get(), 1e-7, &f, nullptr, nullptr), EPC_ERR_UNSUPPORTED);
    EXPECT_NE(std::string(epc_last_error()).find("epc_contact_update_effects"), std::string::npos);
}

TEST(EffectState, BatchMatchesHandleBitForBitWithAllEffects) {
    const ref::Pair pair = ref::steel_on_flat();
    const int32_t effects = EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING;
    auto law = ref::make_law_with(EPC_LAW_THORNTON, pair, effects, 0.6, 0.3, 0.05, EPC_ROLLING_EPSD);
    int64_t slots = 0;
    epc_law_state_size(law.get(), &slots);
    const int64_t n = 64;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> overlap(n), radius(n, 2e-3), mass(n, 1e-4), rate(n), normal(3 * n), slide(3 * n), roll(3 * n);
    std::vector<double> force(n), ft(3 * n), mr(3 * n), state(slots * n, 0.0);
    std::vector<ref::ContactPtr> contacts;
    for (int64_t i = 0; i < n; ++i) contacts.push_back(ref::make_contact(law.get(), radius[i], mass[i]));
    epc_batch b;
    epc_batch_init(&b);
    b.count = n;
    b.overlap = overlap.data();
    b.effective_radius = radius.data();
    b.effective_mass = mass.data();
    b.overlap_rate = rate.data();
    b.normal = normal.data();
    b.tangential_increment = slide.data();
    b.rotation_increment = roll.data();
    b.tangential_force = ft.data();
    b.rolling_torque = mr.data();
    b.state = state.data();
    b.state_slot_stride = n;
    b.state_contact_stride = 1;
    b.force = force.data();
    const double dy = ref::yield_overlap(pair.effective_modulus(), pair.yield_pressure(), 2e-3);
    for (int t = 0; t < 300; ++t) {
        for (int64_t i = 0; i < n; ++i) {
            overlap[i] = dy * (20 + 20 * std::sin(0.07 * t + i)) + dy * u(rng);
            rate[i] = u(rng);
            double nx = u(rng) * 0.1, ny = u(rng) * 0.1, nz = 1.0, len = std::sqrt(nx * nx + ny * ny + nz * nz);
            normal[3 * i] = nx / len, normal[3 * i + 1] = ny / len, normal[3 * i + 2] = nz / len;
            for (int k = 0; k < 3; ++k) slide[3 * i + k] = 1e-8 * u(rng), roll[3 * i + k] = 1e-4 * u(rng);
        }
        ASSERT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << epc_last_error();
        for (int64_t i = 0; i < n; ++i) {
            ref::Step s;
            s.overlap = overlap[i];
            s.rate = rate[i];
            for (int k = 0; k < 3; ++k) s.normal[k] = normal[3 * i + k], s.slide[k] = slide[3 * i + k], s.roll[k] = roll[3 * i + k];
            const epc_contact_output out = ref::update(contacts[i].get(), s);
            ASSERT_EQ(std::memcmp(&out.force, &force[i], sizeof(double)), 0);
            ASSERT_EQ(std::memcmp(out.tangential_force, &ft[3 * i], 3 * sizeof(double)), 0);
            ASSERT_EQ(std::memcmp(out.rolling_torque, &mr[3 * i], 3 * sizeof(double)), 0);
        }
    }
}
