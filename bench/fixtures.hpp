// Data shared by the benchmarks of one run, built once on first use (not timed): the overlap history of each
// contact count, the effect inputs, and the warm start of each law variant. Google Benchmark calls a benchmark
// function several times (and interleaves repetitions), so each is memoised.
#pragma once

#include <cstdint>
#include <string>

#include "batch_driver.hpp"
#include "effect_inputs.hpp"
#include "history.hpp"

namespace epc_bench {

// Must be called once before any benchmark runs (from main).
void set_history_budget(double mib);

const OverlapHistory& history_for(std::int64_t contacts);
const EffectInputs& effect_inputs_for(std::int64_t contacts);
// `key` names the law variant (law and effects) that `law` is; one warm start per (key, contacts).
const WarmStart& warm_start_for(const std::string& key, const epc_law* law, std::int64_t contacts);

}  // namespace epc_bench
