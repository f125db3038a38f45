#include "epcontact/core/batch.hpp"

#include <string>

namespace epcontact {

std::string indexed(const char* array, std::int64_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

namespace {

void require_array(const char* name, const void* pointer, std::int64_t stride, bool output, std::int64_t count) {
    if (!pointer) fail(Status::null_pointer, std::string(name) + " is NULL");
    if (stride < 0 || (output && stride == 0 && count > 1))
        fail(Status::invalid_argument, std::string(name) + "_stride = " + std::to_string(stride) +
                                           (output ? ": must be > 0 for an output" : ": must be >= 0"));
}

}  // namespace

void batch_update(const AnyLaw& law, const BatchView& b) {
    if (b.count < 0) fail(Status::invalid_argument, "count = " + std::to_string(b.count) + ": must be >= 0");
    if (b.count == 0) return;
    require_array("overlap", b.overlap, b.overlap_stride, false, b.count);
    require_array("effective_radius", b.effective_radius, b.effective_radius_stride, false, b.count);
    require_array("force", b.force, b.force_stride, true, b.count);
    if (b.stiffness) require_array("stiffness", b.stiffness, b.stiffness_stride, true, b.count);
    if (b.contact_radius) require_array("contact_radius", b.contact_radius, b.contact_radius_stride, true, b.count);
    if (b.branch) require_array("branch", b.branch, b.branch_stride, true, b.count);
    visit_law(law, [&](auto tag, const auto& p) {
        using Law = decltype(tag);
        if constexpr (Law::state_size > 0) {
            if (!b.state) fail(Status::null_pointer, std::string("state is NULL but law ") + Law::name + " keeps " +
                                                         std::to_string(Law::state_size) + " doubles per contact");
            // Slots of one contact, and contacts of one slot, must not land on the same element.
            const bool distinct = (b.state_contact_stride >= Law::state_size && b.state_slot_stride == 1) ||
                                  (b.state_slot_stride >= b.count && b.state_contact_stride == 1) ||
                                  (b.state_contact_stride > 0 && b.state_slot_stride > 0 &&
                                   (b.state_slot_stride >= b.count * b.state_contact_stride ||
                                    b.state_contact_stride >= Law::state_size * b.state_slot_stride));
            if (!distinct)
                fail(Status::invalid_argument,
                     "state strides (slot " + std::to_string(b.state_slot_stride) + ", contact " +
                         std::to_string(b.state_contact_stride) + ") overlap for count " + std::to_string(b.count) +
                         " and " + std::to_string(Law::state_size) +
                         " slots: use SoA (slot = count, contact = 1) or AoS (slot = 1, contact = state size)");
        }
        validate_batch<Law>(law, p, b);
        run_batch<Law>(p, b);
    });
}

}  // namespace epcontact
