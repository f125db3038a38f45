// The batched call and the impact driver of the C ABI: each converts C types and forwards to one core call.
#include "batch_fields.hpp"
#include "boundary.hpp"
#include "epcontact/core/impact.hpp"
#include "epcontact/epcontact.h"
#include "handles.hpp"

using namespace epcontact;
using epcontact::capi::guarded;
using epcontact::capi::require_pointer;
using epcontact::capi::require_struct_size;

extern "C" {

int32_t epc_batch_init(epc_batch* batch) {
    return guarded([&] {
        require_pointer(batch, "batch");
        *batch = capi::from_view(BatchView{});
    });
}

int32_t epc_batch_update(const epc_law* law, const epc_batch* batch) {
    return guarded([&] {
        require_pointer(law, "law");
        require_pointer(batch, "batch");
        require_struct_size(batch->struct_size, sizeof(epc_batch), "epc_batch");
        batch_update(law->law, capi::to_view(*batch));
    });
}

int32_t epc_normal_impact(const epc_law* law, double effective_radius, double effective_mass, double impact_velocity,
                          double time_step, epc_impact_result* result) {
    return guarded([&] {
        require_pointer(law, "law");
        require_pointer(result, "result");
        require_struct_size(result->struct_size, sizeof(epc_impact_result), "epc_impact_result");
        const ImpactResult r = normal_impact(law->law, effective_radius, effective_mass, impact_velocity, time_step);
        result->restitution = r.restitution;
        result->max_overlap = r.max_overlap;
        result->max_force = r.max_force;
        result->contact_time = r.contact_time;
        result->time_step = r.time_step;
        result->steps = r.steps;
    });
}

}  // extern "C"
