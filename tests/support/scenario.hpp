// Shared set-up of the hot-path tests (threads, allocations, checkpoint): one law per (catalogue law, effect
// combination) on a fixed steel pair, and a deterministic load / unload / re-load path per contact with every
// effect input filled. Only the public C header is used.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "epcontact/epcontact.h"

namespace scenario {

// A law of the loaded library's catalogue (epc_law_info_get), in catalogue order.
struct LawEntry {
    int32_t id;
    std::string name;
};
std::vector<LawEntry> catalogue();

// Every combination of EPC_EFFECT_DAMPING, _TANGENTIAL and _ROLLING (0 to 7).
constexpr int32_t effect_combinations = 8;

// Steel sphere (E 210 GPa, ν 0.3, σ_y 1 GPa) against a softer aluminium-like sphere (70 GPa, 0.33, 0.3 GPa), or
// against a rigid flat; effects with restitution 0.6, μ 0.3, μ_r 0.02, EPSD rolling (model `rolling_model`).
epc_law_config config(int32_t law, int32_t effects, bool rigid_flat, int32_t rolling_model = EPC_ROLLING_EPSD);

constexpr double radius = 2.5e-3; // m, R* of every contact here
constexpr double mass = 1.6e-4;   // kg, m* of every contact here

// The law or nullptr; *message gets epc_last_error() on failure.
epc_law* create(const epc_law_config& c, std::string* message);

// Inputs of one update of contact `contact` at step `step` (the same for every call: deterministic). The overlap
// follows load, partial unload, re-load past the old maximum, separation, chattering near zero and deep re-loads,
// in units of `reference` (δ_y for a law that yields), each contact with its own amplitude and phase.
struct Step {
    double overlap, overlap_rate;
    double normal[3], tangential_increment[3], rotation_increment[3];
};
Step step(double reference, int64_t contact, int64_t step);
// The same as the input of epc_contact_update_effects.
epc_contact_input input(const Step& s);

// δ_y of the law at R* = radius, or 1e-4 R* for a law without yield.
double reference_overlap(const epc_law* law);

// Fields of a batch's input and output records (AoS: offsets in a contact's record; SoA: field f's array starts
// at f * count and holds one double per contact, three for the vector fields from NORMAL / TANGENTIAL_FORCE on).
enum InField { OVERLAP = 0, RATE = 1, RADIUS = 2, MASS = 3, NORMAL = 4, TANGENTIAL = 7, ROTATION = 10, IN_FIELDS = 13 };
enum OutField { FORCE = 0, STIFFNESS = 1, CONTACT_RADIUS = 2, TANGENTIAL_FORCE = 3, ROLLING_TORQUE = 6, OUT_FIELDS = 9 };

// Caller-owned arrays of a batch of `count` contacts, laid out SoA (state slot-major) or AoS (contact-major,
// as LAMMPS history), with every input and output the law's effects need.
struct Batch {
    Batch(const epc_law* law, int64_t count, bool aos);
    // Inputs of `step` for contacts [begin, end) (contact i follows the path of contact number i).
    void fill(double reference, int64_t step, int64_t begin, int64_t end);
    // The epc_batch of contacts [begin, end): pointers offset into the shared arrays, the same strides.
    epc_batch view(int64_t begin, int64_t end);
    // Component d of contact i's input or output field f, and its state slot k.
    double& in(int64_t i, int f, int d = 0) {
        return inputs[aos ? i * IN_FIELDS + f + d : f * count + (f >= NORMAL ? 3 * i : i) + d];
    }
    double& out(int64_t i, int f, int d = 0) {
        return outputs[aos ? i * OUT_FIELDS + f + d : f * count + (f >= TANGENTIAL_FORCE ? 3 * i : i) + d];
    }
    double& slot(int64_t i, int64_t k) { return state[aos ? i * slots + k : k * count + i]; }
    int64_t count, slots;
    bool aos;
    std::vector<double> inputs, outputs, state;
    std::vector<int32_t> branch;
};

}  // namespace scenario
