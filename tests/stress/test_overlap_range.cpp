// Overlaps over the whole range a law accepts, from denormals to epc_law_scales.max_overlap, and the defined
// behaviour beyond: EPC_ERR_OVERLAP_RANGE with outputs and state untouched. Negative overlaps are separation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "law_test.hpp"
#include "path_walker.hpp"

namespace {

struct OverlapRange : stress::LawTest {};
using limits = std::numeric_limits<double>;

// Denormals, the smallest normal, 1e-300 R*, then 8 points per decade up to the largest accepted overlap.
std::vector<double> overlap_ladder(double radius, double max_overlap) {
    std::vector<double> d = {limits::denorm_min(), 2 * limits::denorm_min(), limits::min() / 1024, limits::min() / 2,
                             limits::min(), 1e-300 * radius};
    for (double x = 1e-300 * radius * std::pow(10.0, 0.125); x < max_overlap; x *= std::pow(10.0, 0.125))
        d.push_back(x);
    d.push_back(std::nextafter(max_overlap, 0.0));
    d.push_back(max_overlap);
    return d;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

TEST_P(OverlapRange, VirginLoadingFromDenormalsToTheLargestAcceptedOverlap) {
    for (const auto& pair : stress::representative_pairs()) {
        auto law = stress::create_law(law_case(), pair);
        ASSERT_NE(law, nullptr);
        const double R = pair.effective_radius();
        const epc_law_scales s = stress::scales_of(law.get(), R);
        ASSERT_TRUE(std::isfinite(s.max_overlap) && s.max_overlap > 0);
        stress::PathWalker walker(law.get(), R, law_case().name + " on " + pair.name + ", virgin loading");
        for (double d : overlap_ladder(R, s.max_overlap)) {
            walker.step(d);
            if (HasFatalFailure()) return;
            // Virgin loading is path independent: one update from a fresh contact gives the same force.
            auto fresh = stress::create_contact(law.get(), R);
            double f = -1;
            ASSERT_EQ(epc_contact_update(fresh.get(), d, &f, nullptr, nullptr), EPC_OK) << epc_last_error();
            EXPECT_LE(std::fabs(f - walker.force()), 1e-9 * walker.force())
                << pair.name << ": loading in one step to " << d << " m gives " << f << " N, in steps "
                << walker.force() << " N";
        }
        EXPECT_GT(walker.force(), 0.0) << "no force at the largest accepted overlap";
    }
}

TEST_P(OverlapRange, BeyondTheRangeFailsAndLeavesOutputsAndStateUntouched) {
    for (const auto& pair : stress::representative_pairs()) {
        auto law = stress::create_law(law_case(), pair);
        ASSERT_NE(law, nullptr);
        const double R = pair.effective_radius();
        const epc_law_scales s = stress::scales_of(law.get(), R);
        const double max = s.max_overlap;
        auto contact = stress::create_contact(law.get(), R);
        double f0 = -1;
        ASSERT_EQ(epc_contact_update(contact.get(), 0.3 * max, &f0, nullptr, nullptr), EPC_OK);
        ASSERT_EQ(epc_contact_update(contact.get(), 0.2 * max, &f0, nullptr, nullptr), EPC_OK);
        const std::vector<double> state = stress::get_state(contact.get(), law_case().state_size);
        const int32_t branch = stress::branch_of(contact.get());
        for (double d : {std::nextafter(max, limits::infinity()), max * (1 + 1e-12), 2 * max, 1e300, limits::max()}) {
            double f = 123, k = 456, a = 789;
            EXPECT_EQ(epc_contact_update(contact.get(), d, &f, &k, &a), EPC_ERR_OVERLAP_RANGE) << d;
            EXPECT_NE(std::string(epc_last_error()).find("overlap"), std::string::npos) << epc_last_error();
            EXPECT_TRUE(f == 123 && k == 456 && a == 789) << "outputs written by a rejected update at " << d;
            EXPECT_TRUE(same_bits(stress::get_state(contact.get(), law_case().state_size), state)) << d;
            EXPECT_EQ(stress::branch_of(contact.get()), branch) << d;
        }
        double f1 = -1;
        ASSERT_EQ(epc_contact_update(contact.get(), 0.2 * max, &f1, nullptr, nullptr), EPC_OK);
        EXPECT_EQ(f1, f0) << "the contact does not carry on where it was before the rejected updates";

        // The batch: one contact beyond the range rejects the whole call, and nothing is written.
        const int64_t n = 4, slots = law_case().state_size;
        std::vector<double> overlap = {0.1 * max, 0.5 * max, std::nextafter(max, 2 * max), max};
        std::vector<double> st(static_cast<size_t>(std::max<int64_t>(slots, 1) * n), 0.0);
        std::vector<double> force(n, -7), stiffness(n, -7), radius_out(n, -7);
        std::vector<int32_t> branches(n, -7);
        epc_batch b;
        epc_batch_init(&b);
        b.count = n;
        b.overlap = overlap.data();
        b.effective_radius = &R;
        b.effective_radius_stride = 0;
        b.state = slots > 0 ? st.data() : nullptr;
        b.state_slot_stride = 1;
        b.state_contact_stride = slots;
        b.force = force.data();
        b.stiffness = stiffness.data();
        b.contact_radius = radius_out.data();
        b.branch = branches.data();
        EXPECT_EQ(epc_batch_update(law.get(), &b), EPC_ERR_OVERLAP_RANGE);
        EXPECT_NE(std::string(epc_last_error()).find("overlap[2]"), std::string::npos) << epc_last_error();
        for (int64_t i = 0; i < n; ++i)
            EXPECT_TRUE(force[i] == -7 && stiffness[i] == -7 && radius_out[i] == -7 && branches[i] == -7) << i;
        for (double x : st) EXPECT_EQ(x, 0.0);
        overlap[2] = max;
        EXPECT_EQ(epc_batch_update(law.get(), &b), EPC_OK) << "exactly max_overlap is accepted: " << epc_last_error();
    }
}

TEST_P(OverlapRange, NegativeOverlapIsSeparationAndForgetsNothing) {
    const auto pair = stress::steel_on_flat();
    auto law = stress::create_law(law_case(), pair);
    ASSERT_NE(law, nullptr);
    const double R = pair.effective_radius();
    const epc_law_scales s = stress::scales_of(law.get(), R);
    const double d_ref = stress::reference_overlap(s, R);
    auto contact = stress::create_contact(law.get(), R);
    double f = -1;
    ASSERT_EQ(epc_contact_update(contact.get(), 20 * d_ref, &f, nullptr, nullptr), EPC_OK);
    double at_half = -1;
    ASSERT_EQ(epc_contact_update(contact.get(), 10 * d_ref, &at_half, nullptr, nullptr), EPC_OK);
    for (double d : {0.0, -0.0, -limits::denorm_min(), -1e-300, -R, -1e300, -limits::max()}) {
        double k = -1, a = -1;
        ASSERT_EQ(epc_contact_update(contact.get(), d, &f, &k, &a), EPC_OK) << d << ": " << epc_last_error();
        EXPECT_EQ(f, 0.0) << d;
        EXPECT_EQ(a, 0.0) << d;
        EXPECT_TRUE(std::isfinite(k) && k >= 0) << d;
        EXPECT_EQ(stress::branch_of(contact.get()), EPC_BRANCH_SEPARATED) << d;
    }
    // Plastic deformation is permanent: coming back after a separation gives the force it gave before.
    double again = -1;
    ASSERT_EQ(epc_contact_update(contact.get(), 10 * d_ref, &again, nullptr, nullptr), EPC_OK);
    EXPECT_EQ(again, at_half);
}

STRESS_FOR_EVERY_LAW(OverlapRange);
