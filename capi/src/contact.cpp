// Per-contact handles, the batched call and the impact driver of the C ABI.
#include <cmath>
#include <string>

#include "boundary.hpp"
#include "epcontact/core/batch.hpp"
#include "epcontact/core/impact.hpp"
#include "epcontact/core/input_bounds.hpp"
#include "epcontact/epcontact.h"
#include "handles.hpp"

using namespace epcontact;
using epcontact::capi::guarded;
using epcontact::capi::require_pointer;
using epcontact::capi::require_struct_size;

namespace {

// Runs f(Composite{}, parameters, typed state) on a copy of the handle's state; the copy is written back only if f
// returns normally, so a throwing check leaves the handle untouched.
template <class F>
void with_typed_state(epc_contact* c, F&& f) {
    visit_composite(c->law->law, [&](auto composite, const auto& p) {
        using C = decltype(composite);
        typename C::State s{};
        for (int k = 0; k < C::state_size; ++k) s[k] = c->state[k];
        f(composite, p, s);
        for (int k = 0; k < C::state_size; ++k) c->state[k] = s[k];
    });
}

void copy3(double* out, const Vec3& v) {
    out[0] = v.x();
    out[1] = v.y();
    out[2] = v.z();
}

}  // namespace

extern "C" {

int32_t epc_contact_create(const epc_law* law, double effective_radius, double effective_mass, epc_contact** contact) {
    if (contact) *contact = nullptr;
    return guarded([&] {
        require_pointer(contact, "contact");
        require_pointer(law, "law");
        require_positive("effective_radius", effective_radius);
        bounds::require_in_range("effective_radius", effective_radius, bounds::min_radius, bounds::max_radius, "m");
        require_non_negative("effective_mass", effective_mass);
        if (!(effective_mass <= bounds::max_mass))
            bounds::fail_range("effective_mass", effective_mass, 0.0, bounds::max_mass, "kg");
        auto c = new epc_contact{};
        c->law = law;
        c->effective_radius = effective_radius;
        c->effective_mass = effective_mass;
        c->state_size = visit_composite(law->law, [](auto composite, const auto&) { return int64_t{decltype(composite)::state_size}; });
        *contact = c;
    });
}

void epc_contact_destroy(epc_contact** contact) {
    if (!contact) return;
    delete *contact;
    *contact = nullptr;
}

int32_t epc_contact_update(epc_contact* contact, double overlap, double* force, double* stiffness,
                           double* contact_radius) {
    return guarded([&] {
        require_pointer(contact, "contact");
        require_pointer(force, "force");
        if (contact->law->law.effects != 0)
            fail(Status::unsupported, "this law was created with effects " + std::to_string(contact->law->law.effects) +
                                          ": use epc_contact_update_effects, which takes their inputs");
        check_contact_inputs(contact->law->law, overlap, contact->effective_radius, 0);
        with_typed_state(contact, [&](auto composite, const auto& p, auto& s) {
            using C = decltype(composite);
            ContactInput in;
            in.overlap = overlap;
            in.effective_radius = contact->effective_radius;
            const ContactOutput r = C::update(p, contact->law->law.effect_parameters, in, s);
            *force = r.normal.force;
            if (stiffness) *stiffness = r.normal.stiffness;
            if (contact_radius) *contact_radius = r.normal.contact_radius;
            contact->branch = r.normal.branch;
        });
    });
}

int32_t epc_contact_update_effects(epc_contact* contact, const epc_contact_input* input, epc_contact_output* output) {
    return guarded([&] {
        require_pointer(contact, "contact");
        require_pointer(input, "input");
        require_pointer(output, "output");
        require_struct_size(input->struct_size, sizeof(epc_contact_input), "epc_contact_input");
        require_struct_size(output->struct_size, sizeof(epc_contact_output), "epc_contact_output");
        check_contact_inputs(contact->law->law, input->overlap, contact->effective_radius, 0);
        ContactInput in;
        in.overlap = input->overlap;
        in.effective_radius = contact->effective_radius;
        in.effective_mass = contact->effective_mass;
        in.overlap_rate = input->overlap_rate;
        in.normal = Vec3(input->normal);
        in.tangential_increment = Vec3(input->tangential_increment);
        in.rotation_increment = Vec3(input->rotation_increment);
        with_typed_state(contact, [&](auto composite, const auto& p, auto& s) {
            using C = decltype(composite);
            check_effect_inputs<C>(in, 0);
            const ContactOutput r = C::update(p, contact->law->law.effect_parameters, in, s);
            epc_contact_output out{};
            out.struct_size = sizeof out;
            out.force = r.normal.force;
            out.stiffness = r.normal.stiffness;
            out.contact_radius = r.normal.contact_radius;
            out.branch = static_cast<int32_t>(r.normal.branch);
            copy3(out.tangential_force, r.tangential_force);
            copy3(out.rolling_torque, r.rolling_torque);
            *output = out;
            contact->branch = r.normal.branch;
        });
    });
}

int32_t epc_contact_branch(const epc_contact* contact, int32_t* branch) {
    return guarded([&] {
        require_pointer(contact, "contact");
        require_pointer(branch, "branch");
        *branch = static_cast<int32_t>(contact->branch);
    });
}

int32_t epc_contact_reset(epc_contact* contact) {
    return guarded([&] {
        require_pointer(contact, "contact");
        contact->state.fill(0.0);
        contact->branch = Branch::separated;
    });
}

int32_t epc_contact_get_state(const epc_contact* contact, double* state, int64_t capacity) {
    return guarded([&] {
        require_pointer(contact, "contact");
        if (contact->state_size > 0) require_pointer(state, "state");
        if (capacity < contact->state_size)
            fail(Status::capacity, "capacity = " + std::to_string(capacity) + ": the law keeps " +
                                       std::to_string(contact->state_size) + " doubles per contact");
        for (int64_t k = 0; k < contact->state_size; ++k) state[k] = contact->state[k];
    });
}

int32_t epc_contact_set_state(epc_contact* contact, const double* state, int64_t count) {
    return guarded([&] {
        require_pointer(contact, "contact");
        if (count != contact->state_size)
            fail(Status::capacity, "count = " + std::to_string(count) + ": the law keeps " +
                                       std::to_string(contact->state_size) + " doubles per contact");
        if (count > 0) require_pointer(state, "state");
        with_typed_state(contact, [&](auto composite, const auto& p, auto& s) {
            using C = decltype(composite);
            for (int k = 0; k < C::state_size; ++k) s[k] = state[k];
            C::check_state(p, contact->effective_radius, s);
        });
    });
}

int32_t epc_batch_init(epc_batch* batch) {
    return guarded([&] {
        require_pointer(batch, "batch");
        *batch = epc_batch{};
        batch->struct_size = sizeof *batch;
        batch->overlap_stride = batch->effective_radius_stride = batch->effective_mass_stride = 1;
        batch->force_stride = batch->stiffness_stride = batch->contact_radius_stride = batch->branch_stride = 1;
        batch->overlap_rate_stride = 1;
        batch->normal_stride = batch->tangential_increment_stride = batch->rotation_increment_stride = 3;
        batch->tangential_force_stride = batch->rolling_torque_stride = 3;
    });
}

int32_t epc_batch_update(const epc_law* law, const epc_batch* batch) {
    return guarded([&] {
        require_pointer(law, "law");
        require_pointer(batch, "batch");
        require_struct_size(batch->struct_size, sizeof(epc_batch), "epc_batch");
        BatchView v;
        v.count = batch->count;
        v.overlap = batch->overlap;
        v.overlap_stride = batch->overlap_stride;
        v.effective_radius = batch->effective_radius;
        v.effective_radius_stride = batch->effective_radius_stride;
        v.effective_mass = batch->effective_mass;
        v.effective_mass_stride = batch->effective_mass_stride;
        v.state = batch->state;
        v.state_slot_stride = batch->state_slot_stride;
        v.state_contact_stride = batch->state_contact_stride;
        v.force = batch->force;
        v.force_stride = batch->force_stride;
        v.stiffness = batch->stiffness;
        v.stiffness_stride = batch->stiffness_stride;
        v.contact_radius = batch->contact_radius;
        v.contact_radius_stride = batch->contact_radius_stride;
        v.branch = batch->branch;
        v.branch_stride = batch->branch_stride;
        v.overlap_rate = batch->overlap_rate;
        v.overlap_rate_stride = batch->overlap_rate_stride;
        v.normal = batch->normal;
        v.normal_stride = batch->normal_stride;
        v.tangential_increment = batch->tangential_increment;
        v.tangential_increment_stride = batch->tangential_increment_stride;
        v.rotation_increment = batch->rotation_increment;
        v.rotation_increment_stride = batch->rotation_increment_stride;
        v.tangential_force = batch->tangential_force;
        v.tangential_force_stride = batch->tangential_force_stride;
        v.rolling_torque = batch->rolling_torque;
        v.rolling_torque_stride = batch->rolling_torque_stride;
        batch_update(law->law, v);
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
