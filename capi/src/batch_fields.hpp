// The one list of epc_batch's fields (after struct_size), in declaration order. The C ABI converts epc_batch to the
// core's BatchView, fills epc_batch_init's defaults from BatchView{} and checks at compile time that both structs
// hold exactly these fields with the same types: a field added to one and not the other does not compile.
#pragma once

#include <cstddef>
#include <type_traits>

#include "epcontact/core/kernels/batch.hpp"
#include "epcontact/epcontact.h"

#define EPC_BATCH_FIELDS(X)                                                                                         \
    X(count) X(overlap) X(overlap_stride) X(effective_radius) X(effective_radius_stride) X(effective_mass)            \
    X(effective_mass_stride) X(state) X(state_slot_stride) X(state_contact_stride) X(force) X(force_stride)         \
    X(stiffness) X(stiffness_stride) X(contact_radius) X(contact_radius_stride) X(branch) X(branch_stride)          \
    X(overlap_rate) X(overlap_rate_stride) X(normal) X(normal_stride) X(tangential_increment)                       \
    X(tangential_increment_stride) X(rotation_increment) X(rotation_increment_stride) X(tangential_force)           \
    X(tangential_force_stride) X(rolling_torque) X(rolling_torque_stride)

namespace epcontact::capi {

#define EPC_SAME_FIELD(f)                                                                                           \
    static_assert(std::is_same_v<decltype(epc_batch::f), decltype(BatchView::f)>, "epc_batch." #f " vs BatchView");  \
    static_assert(offsetof(epc_batch, f) - offsetof(epc_batch, count) == offsetof(BatchView, f),                    \
                  "epc_batch." #f " out of order in BatchView");
EPC_BATCH_FIELDS(EPC_SAME_FIELD)
#undef EPC_SAME_FIELD
static_assert(sizeof(epc_batch) == sizeof(std::int64_t) + sizeof(BatchView), "epc_batch and BatchView differ");

inline BatchView to_view(const epc_batch& b) {
    BatchView v;
#define EPC_COPY_FIELD(f) v.f = b.f;
    EPC_BATCH_FIELDS(EPC_COPY_FIELD)
#undef EPC_COPY_FIELD
    return v;
}

inline epc_batch from_view(const BatchView& v) {
    epc_batch b{};
    b.struct_size = sizeof b;
#define EPC_COPY_FIELD(f) b.f = v.f;
    EPC_BATCH_FIELDS(EPC_COPY_FIELD)
#undef EPC_COPY_FIELD
    return b;
}

}  // namespace epcontact::capi
