#include "fixtures.hpp"

#include <map>
#include <memory>
#include <utility>

#include "catalogue.hpp"

namespace epc_bench {

namespace {
double history_budget_bytes = 64.0 * 1024 * 1024;
}

void set_history_budget(double mib) { history_budget_bytes = mib * 1024 * 1024; }

const OverlapHistory& history_for(std::int64_t contacts) {
    static std::map<std::int64_t, std::unique_ptr<OverlapHistory>> cache;
    auto& entry = cache[contacts];
    if (!entry) {
        HistoryShape shape;
        shape.contacts = contacts;
        shape.window_steps = window_steps_for(contacts, history_budget_bytes);
        shape.yield_overlap_per_radius = yield_overlap_per_radius();
        entry = std::make_unique<OverlapHistory>(shape);
    }
    return *entry;
}

const EffectInputs& effect_inputs_for(std::int64_t contacts) {
    static std::map<std::int64_t, std::unique_ptr<EffectInputs>> cache;
    auto& entry = cache[contacts];
    if (!entry) entry = std::make_unique<EffectInputs>(history_for(contacts), true);
    return *entry;
}

const WarmStart& warm_start_for(const std::string& key, const epc_law* law, std::int64_t contacts) {
    static std::map<std::pair<std::string, std::int64_t>, std::unique_ptr<WarmStart>> cache;
    auto& entry = cache[{key, contacts}];
    if (!entry) {
        std::int32_t effects = 0;
        check(epc_law_effects(law, &effects), "epc_law_effects");
        const EffectInputs* inputs = effects != 0 ? &effect_inputs_for(contacts) : nullptr;
        entry = std::make_unique<WarmStart>(warm_up(law, history_for(contacts), inputs));
    }
    return *entry;
}

}  // namespace epc_bench
