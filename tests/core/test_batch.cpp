// The batched SoA/AoS path and the per-contact handle run the same expressions: bit-identical forces and states.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "reference.hpp"

namespace {

void compare_paths(int32_t law_id, bool aos) {
    const ref::Pair pair = ref::steel_on_flat();
    auto law = ref::make_law(law_id, pair);
    int64_t slots = 0;
    ASSERT_EQ(epc_law_state_size(law.get(), &slots), EPC_OK);
    const int64_t n = 257, steps = 400;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> radius(n), overlap(n), force(n), stiffness(n), contact_radius(n);
    std::vector<double> state(static_cast<size_t>(std::max<int64_t>(slots, 1) * n), 0.0);
    std::vector<int32_t> branch(n);
    std::vector<ref::ContactPtr> contacts;
    for (int64_t i = 0; i < n; ++i) {
        radius[i] = 1e-4 + 1e-2 * u(rng);
        contacts.push_back(ref::make_contact(law.get(), radius[i]));
    }
    epc_batch b;
    ASSERT_EQ(epc_batch_init(&b), EPC_OK);
    b.count = n;
    b.overlap = overlap.data();
    b.effective_radius = radius.data();
    b.state = state.data();
    b.state_slot_stride = aos ? 1 : n;
    b.state_contact_stride = aos ? slots : 1;
    b.force = force.data();
    b.stiffness = stiffness.data();
    b.contact_radius = contact_radius.data();
    b.branch = branch.data();
    std::vector<double> phase(n);
    for (auto& p : phase) p = 6.28 * u(rng);
    for (int64_t t = 0; t < steps; ++t) {
        for (int64_t i = 0; i < n; ++i) {
            epc_law_scales s{};
            s.struct_size = sizeof s;
            ASSERT_EQ(epc_law_scales_get(law.get(), radius[i], &s), EPC_OK);
            // Load/unload/re-load/separate: a drifting oscillation from below 0 to ~60 δ_y, with noise.
            const double dy = s.yield_overlap > 0 ? s.yield_overlap : 1e-6 * radius[i];
            overlap[i] = dy * (30 * (1 + std::sin(0.05 * t + phase[i])) * (0.3 + 0.7 * t / steps) - 2 + 4 * u(rng));
        }
        ASSERT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << epc_last_error();
        for (int64_t i = 0; i < n; ++i) {
            double f, k, a;
            ASSERT_EQ(epc_contact_update(contacts[i].get(), overlap[i], &f, &k, &a), EPC_OK);
            ASSERT_EQ(std::memcmp(&f, &force[i], sizeof f), 0) << "contact " << i << " step " << t;
            ASSERT_EQ(std::memcmp(&k, &stiffness[i], sizeof k), 0);
            ASSERT_EQ(std::memcmp(&a, &contact_radius[i], sizeof a), 0);
            int32_t br;
            epc_contact_branch(contacts[i].get(), &br);
            ASSERT_EQ(br, branch[i]);
            std::vector<double> handle_state(static_cast<size_t>(slots));
            ASSERT_EQ(epc_contact_get_state(contacts[i].get(), handle_state.data(), slots), EPC_OK);
            for (int64_t k2 = 0; k2 < slots; ++k2)
                ASSERT_EQ(std::memcmp(&handle_state[k2], &state[k2 * b.state_slot_stride + i * b.state_contact_stride],
                                      sizeof(double)), 0);
        }
    }
}

}  // namespace

TEST(Batch, HertzMatchesHandleBitForBit) { compare_paths(EPC_LAW_HERTZ, false); }
TEST(Batch, ThorntonSoAMatchesHandleBitForBit) { compare_paths(EPC_LAW_THORNTON, false); }
TEST(Batch, ThorntonAoSMatchesHandleBitForBit) { compare_paths(EPC_LAW_THORNTON, true); }

TEST(Batch, ZeroStrideBroadcastsTheRadiusAndOutputsMayAliasTheOverlap) {
    auto law = ref::make_law(EPC_LAW_HERTZ, ref::steel_on_flat());
    const double R = 2e-3;
    std::vector<double> data = {1e-7, 2e-7, 3e-7};
    const std::vector<double> overlaps = data;
    epc_batch b;
    epc_batch_init(&b);
    b.count = 3;
    b.overlap = data.data();
    b.effective_radius = &R;
    b.effective_radius_stride = 0;
    b.force = data.data();  // in place
    ASSERT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << epc_last_error();
    const double Es = ref::steel_on_flat().effective_modulus();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(data[i], ref::hertz_force(Es, R, overlaps[i]), 1e-13 * data[i]);
}

TEST(Batch, EmptyBatchIsFine) {
    auto law = ref::make_law(EPC_LAW_THORNTON, ref::steel_on_flat());
    epc_batch b;
    epc_batch_init(&b);
    EXPECT_EQ(epc_batch_update(law.get(), &b), EPC_OK);
}
