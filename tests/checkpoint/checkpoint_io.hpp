// The checkpoint file format (tests/checkpoint/README.md): plain text, one record per contact, every double in
// C99 hex-float form ("%a"), which strtod reads back exactly. Shared by the program that writes the file and the
// test that reads it; both see only the public C header.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "epcontact/epcontact.h"

namespace checkpoint {

// One update of the continuation: its inputs and what the library returned.
struct Step {
    epc_contact_input input;
    epc_contact_output output;
};

struct Record {
    std::string law_name;
    epc_law_config config;
    double effective_radius = 0, effective_mass = 0;
    int64_t history_steps = 0;           // updates that built `state` (for the reader's information)
    std::vector<std::string> slot_names; // epc_law_state_slot_name, in order
    std::vector<double> state;           // the stored state, as epc_contact_get_state wrote it
    std::vector<Step> continuation;      // updates from `state` on
    std::vector<double> final_state;     // the state after the last of them
};

constexpr const char* magic = "epcontact-checkpoint 1";

void write(std::FILE* out, const std::string& written_by, const std::vector<Record>& records);
// Reads the whole file; on a format error returns false with a message naming the line.
bool read(const std::string& path, std::string* written_by, std::vector<Record>* records, std::string* error);

}  // namespace checkpoint
