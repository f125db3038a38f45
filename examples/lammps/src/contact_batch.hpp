// Caller-owned arrays for one epc_batch_update of one law: the contacts of that law gathered from the neighbour
// list (or the wall) in one step. Arrays only grow (doubling), so after the first steps no step allocates.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "epcontact/epcontact.h"

namespace epc_lammps {

struct ContactBatch {
    const epc_law* law = nullptr;
    int64_t state_size = 0;
    int32_t effects = 0;
    std::vector<int> swap_signs;  // per state slot, from epc_law_state_slot_swap_sign
    // EPC_EFFECT_ADHESION: the state slot "adhesion_attached" (1 while the contact holds, also at negative overlap
    // down to its pull-off point; the library sets it to 0 when the contact lets go); -1 without adhesion.
    int64_t attached_slot = -1;

    int64_t count = 0;
    // Inputs (vectors: 3 doubles per contact). The state is SoA: slot k of contact c at state[k * capacity() + c],
    // so that the library's vector kernel loads a slot of several contacts with one instruction (AoS, a slot's
    // values lie state_size doubles apart and are loaded one by one).
    std::vector<double> overlap, radius, mass, rate, normal, tangential_increment, rotation_increment, state;
    // Outputs.
    std::vector<double> force, tangential_force, rolling_torque;
    std::vector<int32_t> branch;  // written only if with_branch (per-contact output)
    bool with_branch = false;
    std::vector<double> stiffness;  // dF/dδ of the normal law, written only if with_stiffness
    bool with_stiffness = false;
    // Who the contact is: atoms (local index; j may be a ghost) and where its history lies (the contact's doubles
    // in LAMMPS's per-neighbour history, or in the wall's per-atom history; nullptr: none).
    std::vector<int> atom_i, atom_j;
    std::vector<double*> history;
    std::vector<int*> touch;  // the pair's touch flag in the neighbour list (the pair style's adhesive contacts)
    std::vector<double> lever_i, lever_j;  // distance from each centre to the contact point

    // Raw pointers to the arrays, for a gather loop that keeps them in registers; valid until the next grow().
    struct Arrays {
        double *overlap, *radius, *mass, *rate, *normal, *tangential_increment, *rotation_increment, *state;
        int64_t state_stride;  // between the slots of a contact: the capacity
        double *force, *tangential_force, *rolling_torque, *lever_i, *lever_j;
        int *atom_i, *atom_j;
        double** history;
        int** touch;
    };

    // Describes the law (state size, effects, swap signs); "" on success.
    std::string bind(const epc_law* l);
    void clear() { count = 0; }
    // Makes room for one more contact and returns its index.
    int64_t push() {
        if (static_cast<std::size_t>(count) == overlap.size()) grow(count + 1);
        return count++;
    }
    // Makes room for at least `needed` contacts (doubling).
    void grow(int64_t needed);
    int64_t capacity() const { return static_cast<int64_t>(overlap.size()); }
    // State slot k of contact c.
    double& slot(int64_t c, int64_t k) { return state[k * capacity() + c]; }
    Arrays arrays();
    // Runs epc_batch_update over the gathered contacts; "" on success, else the library's message.
    std::string evaluate();
};

}  // namespace epc_lammps
