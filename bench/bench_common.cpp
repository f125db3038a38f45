#include "bench_common.hpp"

#include "fixtures.hpp"

namespace epc_bench {

void set_counters(benchmark::State& st, std::int64_t contacts, Traffic traffic, const BranchMix& mix) {
    st.SetItemsProcessed(st.iterations() * contacts);
    st.counters["contacts"] = static_cast<double>(contacts);
    st.counters["state_bytes"] = static_cast<double>(8 * traffic.state);
    st.counters["reads"] = traffic.reads;
    st.counters["writes"] = traffic.writes;
    st.counters["f_sep"] = mix.separated;
    st.counters["f_ela"] = mix.elastic;
    st.counters["f_pla"] = mix.plastic;
    st.counters["f_unl"] = mix.unloading;
    st.counters["f_rel"] = mix.reloading;
}

void time_batch(benchmark::State& st, const std::string& key, const epc_law* law, std::int64_t contacts,
                bool pass_unused_effect_arrays) {
    const OverlapHistory& history = history_for(contacts);
    const WarmStart& warm = warm_start_for(key, law, contacts);
    std::int32_t effects = 0;
    epc_law_effects(law, &effects);
    const EffectInputs* inputs = effects != 0 || pass_unused_effect_arrays ? &effect_inputs_for(contacts) : nullptr;
    BatchDriver driver(law, history, inputs, pass_unused_effect_arrays);
    driver.state() = warm.state;
    const std::int64_t window = history.window_steps(), warmup = history.warmup_steps();
    std::int64_t t = 0;
    std::int32_t status = EPC_OK;
    for (auto _ : st) {
        const double* rate = inputs && inputs->has_rates() ? inputs->window_rate(t) : nullptr;
        status |= driver.step(history.window(t), rate, warmup + t);
        if (++t == window) {
            st.PauseTiming();
            driver.state() = warm.state;
            t = 0;
            st.ResumeTiming();
        }
    }
    if (status != EPC_OK) st.SkipWithError(epc_last_error());
    set_counters(st, contacts, traffic_of(driver.state_size(), driver.effects()), warm.mix);
}

namespace {

// Steps a reference pass (bandwidth or divider floor: stateless apart from its own arrays, so no restore) through
// the stored window, round and round, one step per benchmark iteration.
template <class Pass>
void step_through_window(benchmark::State& st, const OverlapHistory& history, Pass& pass) {
    const std::int64_t window = history.window_steps();
    std::int64_t t = 0;
    for (auto _ : st) {
        pass.step(history.window(t));
        if (++t == window) t = 0;
    }
}

}  // namespace

void time_bound(benchmark::State& st, Traffic traffic, std::int64_t contacts) {
    const OverlapHistory& history = history_for(contacts);
    BandwidthPass pass(traffic, contacts, history.radius());
    step_through_window(st, history, pass);
    set_counters(st, contacts, traffic, BranchMix{});
    st.counters["bytes_per_contact"] = traffic.bytes_per_contact();
    st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * contacts * traffic.bytes_per_contact()));
}

void time_floor(benchmark::State& st, DividerWork work, Traffic traffic, std::int64_t contacts) {
    const OverlapHistory& history = history_for(contacts);
    DividerFloor pass(work, traffic, contacts, history.radius());
    step_through_window(st, history, pass);
    set_counters(st, contacts, traffic, BranchMix{});
    st.counters["square_roots"] = work.square_roots;
    st.counters["divisions"] = work.divisions;
}

void register_error(const std::string& name, const std::string& message) {
    benchmark::RegisterBenchmark(name.c_str(), [message](benchmark::State& st) {
        st.SkipWithError(message.c_str());
        for (auto _ : st) {
        }
    });
}

}  // namespace epc_bench
