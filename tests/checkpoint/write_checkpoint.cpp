// Writes tests/checkpoint/checkpoint.txt: for every law of the catalogue and nine effect variants, one contact
// driven through a load / unload / re-load / chattering history (tests/support/scenario.hpp), its state, and a
// continuation of 24 updates with the outputs this library returned and the state after them.
//   build/tests/checkpoint/epc_write_checkpoint > tests/checkpoint/checkpoint.txt
// Run it only to add records for a new law: the committed file is what an older library wrote, which every later
// one must load and continue to the same numbers (test_checkpoint.cpp). Only the public C header is used.
#include <cstdio>
#include <string>
#include <vector>

#include "checkpoint_io.hpp"
#include "scenario.hpp"

namespace {

struct Variant {
    int32_t effects;
    bool rigid_flat;
    int32_t rolling_model;
    int32_t limit_damping;
};

// The bare law on both bodies, each effect alone, both rolling models, both damping limits, and all together.
constexpr Variant variants[] = {
    {0, false, EPC_ROLLING_EPSD, 0},
    {0, true, EPC_ROLLING_EPSD, 0},
    {EPC_EFFECT_DAMPING, false, EPC_ROLLING_EPSD, 0},
    {EPC_EFFECT_DAMPING, true, EPC_ROLLING_EPSD, 1},
    {EPC_EFFECT_TANGENTIAL, false, EPC_ROLLING_EPSD, 0},
    {EPC_EFFECT_ROLLING, false, EPC_ROLLING_EPSD, 0},
    {EPC_EFFECT_ROLLING | EPC_EFFECT_TANGENTIAL, true, EPC_ROLLING_CONSTANT_TORQUE, 0},
    {EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING, false, EPC_ROLLING_EPSD, 0},
    {EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING, true, EPC_ROLLING_CONSTANT_TORQUE, 1},
};
constexpr int64_t continuation_steps = 24;

bool update(epc_contact* contact, const epc_contact_input& in, epc_contact_output* out) {
    *out = epc_contact_output{};
    out->struct_size = sizeof *out;
    if (epc_contact_update_effects(contact, &in, out) == EPC_OK) return true;
    std::fprintf(stderr, "write_checkpoint: update failed: %s\n", epc_last_error());
    return false;
}

}  // namespace

int main() {
    std::vector<checkpoint::Record> records;
    int64_t index = 0;
    for (const auto& entry : scenario::catalogue()) {
        for (const Variant& v : variants) {
            checkpoint::Record r;
            r.law_name = entry.name;
            r.config = scenario::config(entry.id, v.effects, v.rigid_flat, v.rolling_model);
            r.config.limit_damping = v.limit_damping;
            std::string message;
            epc_law* law = scenario::create(r.config, &message);
            if (!law) {
                std::fprintf(stderr, "write_checkpoint: %s: %s\n", entry.name.c_str(), message.c_str());
                return 1;
            }
            r.effective_radius = scenario::radius;
            r.effective_mass = scenario::mass;
            int64_t slots = 0;
            epc_law_state_size(law, &slots);
            for (int64_t k = 0; k < slots; ++k) {
                const char* name = nullptr;
                epc_law_state_slot_name(law, k, &name);
                r.slot_names.push_back(name);
            }
            epc_contact* contact = nullptr;
            epc_contact_create(law, r.effective_radius, r.effective_mass, &contact);
            // Histories of different lengths leave the contacts in different phases of the path (loading,
            // unloading, separated after yield, chattering), and each record follows its own path (amplitude, phase).
            const double reference = scenario::reference_overlap(law);
            r.history_steps = 30 + (37 * index) % 91;
            epc_contact_output out;
            for (int64_t k = 0; k < r.history_steps; ++k)
                if (!update(contact, scenario::input(scenario::step(reference, index, k)), &out)) return 1;
            r.state.resize(static_cast<size_t>(slots));
            if (slots > 0) epc_contact_get_state(contact, r.state.data(), slots);
            for (int64_t k = r.history_steps; k < r.history_steps + continuation_steps; ++k) {
                checkpoint::Step s;
                s.input = scenario::input(scenario::step(reference, index, k));
                if (!update(contact, s.input, &s.output)) return 1;
                r.continuation.push_back(s);
            }
            r.final_state.resize(static_cast<size_t>(slots));
            if (slots > 0) epc_contact_get_state(contact, r.final_state.data(), slots);
            epc_contact_destroy(&contact);
            epc_law_destroy(&law);
            records.push_back(r);
            ++index;
        }
    }
    checkpoint::write(stdout, epc_version_string(), records);
    return 0;
}
