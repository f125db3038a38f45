#include "contact_batch.hpp"

#include <algorithm>
#include <cstring>

namespace epc_lammps {

std::string ContactBatch::bind(const epc_law* l) {
    law = l;
    count = 0;
    overlap.clear();  // the next grow() lays the arrays out for this law's state size
    state.clear();
    if (epc_law_state_size(law, &state_size) != EPC_OK || epc_law_effects(law, &effects) != EPC_OK)
        return epc_last_error();
    swap_signs.assign(static_cast<std::size_t>(state_size), 1);
    attached_slot = -1;
    for (int64_t s = 0; s < state_size; ++s) {
        if (epc_law_state_slot_swap_sign(law, s, &swap_signs[s]) != EPC_OK) return epc_last_error();
        const char* name = nullptr;
        if (epc_law_state_slot_name(law, s, &name) != EPC_OK) return epc_last_error();
        if (std::strcmp(name, "adhesion_attached") == 0) attached_slot = s;
    }
    if ((effects & EPC_EFFECT_ADHESION) && attached_slot < 0)
        return "an adhesive law without the adhesion_attached state slot (a library older than 0.2.0?)";
    return "";
}

void ContactBatch::grow(int64_t needed) {
    if (static_cast<std::size_t>(needed) <= overlap.size()) return;
    const std::size_t n = needed < 64 ? 64 : 2 * static_cast<std::size_t>(needed);
    for (auto* v : {&overlap, &radius, &mass, &rate, &force, &lever_i, &lever_j}) v->resize(n);
    if (with_stiffness) stiffness.resize(n);
    for (auto* v : {&normal, &tangential_increment, &rotation_increment, &tangential_force, &rolling_torque})
        v->resize(3 * n);
    for (auto* v : {&atom_i, &atom_j, &branch}) v->resize(n);
    history.resize(n);
    touch.resize(n);
    // SoA: the slots of the contacts gathered so far move to their places at the new capacity.
    const std::size_t old = state_size > 0 ? state.size() / static_cast<std::size_t>(state_size) : 0;
    std::vector<double> grown(n * static_cast<std::size_t>(state_size > 0 ? state_size : 1));
    for (int64_t k = 0; k < state_size; ++k)
        std::copy(state.begin() + k * old, state.begin() + k * old + count, grown.begin() + k * n);
    state.swap(grown);
}

ContactBatch::Arrays ContactBatch::arrays() {
    return {overlap.data(), radius.data(), mass.data(), rate.data(), normal.data(), tangential_increment.data(),
            rotation_increment.data(), state.data(), capacity(), force.data(), tangential_force.data(), rolling_torque.data(),
            lever_i.data(), lever_j.data(), atom_i.data(), atom_j.data(), history.data(), touch.data()};
}

std::string ContactBatch::evaluate() {
    if (count == 0) return "";
    epc_batch b;
    epc_batch_init(&b);
    b.count = count;
    b.overlap = overlap.data();
    b.effective_radius = radius.data();
    b.effective_mass = (effects & EPC_EFFECT_DAMPING) ? mass.data() : nullptr;
    b.state = state_size > 0 ? state.data() : nullptr;
    b.state_slot_stride = capacity();  // SoA (slot(c, k))
    b.state_contact_stride = 1;
    b.force = force.data();
    b.overlap_rate = rate.data();
    b.normal = normal.data();
    b.tangential_increment = tangential_increment.data();
    b.rotation_increment = rotation_increment.data();
    b.tangential_force = tangential_force.data();
    b.rolling_torque = rolling_torque.data();
    b.branch = with_branch ? branch.data() : nullptr;
    b.stiffness = with_stiffness ? stiffness.data() : nullptr;
    const int32_t status = epc_batch_update(law, &b);
    if (status == EPC_OK) return "";
    return std::string(epc_status_string(status)) + ": " + epc_last_error();
}

}  // namespace epc_lammps
