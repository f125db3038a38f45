// Pieces both benchmark binaries use: the timed batched pass, the timed bandwidth and divider-floor passes, and the counters every
// entry of the JSON output carries (the report script reads them).
#pragma once

#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "bandwidth_bound.hpp"
#include "batch_driver.hpp"
#include "divider_floor.hpp"
#include "epcontact/epcontact.h"

namespace epc_bench {

// counters: contacts; state_bytes (epc_law_state_size * 8); reads and writes, the doubles per contact of the
// kernel's traffic (bandwidth_bound.hpp: the bound to compare with is bound/r<reads>_s<state>_w<writes>); and the
// branch mix fractions f_sep, f_ela, f_pla, f_unl, f_rel. items_per_second is contacts per second.
void set_counters(benchmark::State& st, std::int64_t contacts, Traffic traffic, const BranchMix& mix);

// Times steps of epc_batch_update over the stored window; every pass of the window starts again from the warm
// start (restoring it is not timed). `key` names the variant for the warm-start cache.
void time_batch(benchmark::State& st, const std::string& key, const epc_law* law, std::int64_t contacts,
                bool pass_unused_effect_arrays = false);

// Times the bandwidth pass of `traffic` over the same stored window.
void time_bound(benchmark::State& st, Traffic traffic, std::int64_t contacts);

// Times the divider-floor pass of `work` on `traffic` over the same stored window (counters as time_bound's, plus
// square_roots and divisions).
void time_floor(benchmark::State& st, DividerWork work, Traffic traffic, std::int64_t contacts);

// Registers a benchmark that only reports why it cannot run (a law the library refused, say).
void register_error(const std::string& name, const std::string& message);

}  // namespace epc_bench
