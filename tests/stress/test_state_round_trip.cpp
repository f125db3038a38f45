// The header's promise behind batch calls with host-owned history: EPC_ERR_INVALID_STATE means "a value no update
// could produce". So every state an update produces must be accepted back, by epc_contact_set_state and by the
// next epc_batch_update — otherwise one contact poisons every later batch call of the whole contact list.
// Tried at overlaps from denormals (where k δ^{3/2} underflows to 0) to the law's range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "law_test.hpp"

namespace {

struct StateRoundTrip : stress::LawTest {};

}  // namespace

TEST_P(StateRoundTrip, EveryStateAnUpdateProducesIsAcceptedBack) {
    const auto pair = stress::steel_on_flat();
    auto law = stress::create_law(law_case(), pair);
    ASSERT_NE(law, nullptr);
    const double R = pair.effective_radius();
    const epc_law_scales s = stress::scales_of(law.get(), R);
    const double dr = stress::reference_overlap(s, R);
    const int64_t slots = law_case().state_size;
    using limits = std::numeric_limits<double>;
    for (double d : {limits::denorm_min(), 1e-320, 1e-310, limits::min(), 1e-300, 1e-250, 1e-230, 1e-220, 1e-200,
                     1e-100, 1e-20, 1e-3 * dr, dr, 10 * dr, s.max_overlap}) {
        auto contact = stress::create_contact(law.get(), R);
        double f = -1;
        ASSERT_EQ(epc_contact_update(contact.get(), d, &f, nullptr, nullptr), EPC_OK) << epc_last_error();
        std::vector<double> state = stress::get_state(contact.get(), slots);
        auto other = stress::create_contact(law.get(), R);
        EXPECT_EQ(epc_contact_set_state(other.get(), state.data(), slots), EPC_OK)
            << "after one update at " << d << " m (force " << f << " N): " << epc_last_error();
        double force = -1;
        epc_batch b;
        epc_batch_init(&b);
        b.count = 1;
        b.overlap = &d;
        b.effective_radius = &R;
        b.state = slots > 0 ? state.data() : nullptr;
        b.state_slot_stride = 1;
        b.state_contact_stride = slots;
        b.force = &force;
        EXPECT_EQ(epc_batch_update(law.get(), &b), EPC_OK)
            << "the next batch call at " << d << " m: " << epc_last_error();
    }
}

STRESS_FOR_EVERY_LAW(StateRoundTrip);
