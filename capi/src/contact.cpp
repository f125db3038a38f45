// Per-contact handles of the C ABI: each function converts C types and forwards to epcontact::Contact.
#include "boundary.hpp"
#include "epcontact/epcontact.h"
#include "handles.hpp"

using namespace epcontact;
using epcontact::capi::guarded;
using epcontact::capi::require_pointer;
using epcontact::capi::require_struct_size;

extern "C" {

int32_t epc_contact_create(const epc_law* law, double effective_radius, double effective_mass, epc_contact** contact) {
    if (contact) *contact = nullptr;
    return guarded([&] {
        require_pointer(contact, "contact");
        require_pointer(law, "law");
        *contact = new epc_contact{Contact(law->law, effective_radius, effective_mass)};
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
        const NormalResponse r = contact->contact.update(overlap);
        *force = r.force;
        if (stiffness) *stiffness = r.stiffness;
        if (contact_radius) *contact_radius = r.contact_radius;
    });
}

int32_t epc_contact_update_effects(epc_contact* contact, const epc_contact_input* input, epc_contact_output* output) {
    return guarded([&] {
        require_pointer(contact, "contact");
        require_pointer(input, "input");
        require_pointer(output, "output");
        require_struct_size(input->struct_size, sizeof(epc_contact_input), "epc_contact_input");
        require_struct_size(output->struct_size, sizeof(epc_contact_output), "epc_contact_output");
        ContactInput in;
        in.overlap = input->overlap;
        in.overlap_rate = input->overlap_rate;
        in.normal = Vec3(input->normal);
        in.tangential_increment = Vec3(input->tangential_increment);
        in.rotation_increment = Vec3(input->rotation_increment);
        const ContactOutput r = contact->contact.update(in);
        epc_contact_output out{};
        out.struct_size = sizeof out;
        out.force = r.normal.force;
        out.stiffness = r.normal.stiffness;
        out.contact_radius = r.normal.contact_radius;
        out.branch = static_cast<int32_t>(r.normal.branch);
        Eigen::Map<Vec3>(out.tangential_force) = r.tangential_force;
        Eigen::Map<Vec3>(out.rolling_torque) = r.rolling_torque;
        *output = out;
    });
}

int32_t epc_contact_branch(const epc_contact* contact, int32_t* branch) {
    return guarded([&] {
        require_pointer(contact, "contact");
        require_pointer(branch, "branch");
        *branch = static_cast<int32_t>(contact->contact.branch());
    });
}

int32_t epc_contact_reset(epc_contact* contact) {
    return guarded([&] {
        require_pointer(contact, "contact");
        contact->contact.reset();
    });
}

int32_t epc_contact_get_state(const epc_contact* contact, double* state, int64_t capacity) {
    return guarded([&] {
        require_pointer(contact, "contact");
        contact->contact.get_state(state, capacity);
    });
}

int32_t epc_contact_set_state(epc_contact* contact, const double* state, int64_t count) {
    return guarded([&] {
        require_pointer(contact, "contact");
        contact->contact.set_state(state, count);
    });
}

}  // extern "C"
