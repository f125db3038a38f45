// The cost side of accuracy versus cost: every law of the catalogue, batched (epc_batch_update, SoA state) and per contact
// (epc_contact_update on one handle per contact), in double, on the overlap histories of history.hpp, for several
// contact counts; plus the bandwidth bound of each law's traffic (bandwidth_bound.hpp). Names:
//   batch/<law>/<contacts>   handle/<law>/<contacts>   bound/<traffic>/<contacts>   floor/<law>/<contacts>
// (floor: the divider floor of divider_floor.hpp, for the laws whose irreducible square roots and divisions are
// counted there.)
// The report script (accuracy_vs_cost.py) turns the JSON output into ns per contact, ratios to Hertz and
// fractions of the bound. Only the force is asked for (no stiffness, contact radius or branch): what every DEM needs.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "catalogue.hpp"
#include "fixtures.hpp"
#include "options.hpp"

using namespace epc_bench;

namespace {

// One handle per contact, created in contact order (so the heap places them roughly in sequence, the best case
// for a host that keeps handles), each started from the warm start.
class HandleSet {
  public:
    HandleSet(const epc_law* law, const OverlapHistory& history) : contacts_(history.contacts()) {
        handles_.reserve(contacts_);
        for (std::int64_t i = 0; i < contacts_; ++i) {
            epc_contact* contact = nullptr;
            check(epc_contact_create(law, history.radius()[i], history.mass()[i], &contact), "epc_contact_create");
            handles_.push_back(contact);
        }
    }
    ~HandleSet() {
        for (epc_contact*& contact : handles_) epc_contact_destroy(&contact);
    }
    HandleSet(const HandleSet&) = delete;
    HandleSet& operator=(const HandleSet&) = delete;

    // Copies the SoA state (slot k of contact i at k * N + i) into the handles.
    void set_state(const std::vector<double>& soa, std::int64_t slots) {
        if (slots == 0) return;
        std::vector<double> one(slots);
        for (std::int64_t i = 0; i < contacts_; ++i) {
            for (std::int64_t k = 0; k < slots; ++k) one[k] = soa[k * contacts_ + i];
            check(epc_contact_set_state(handles_[i], one.data(), slots), "epc_contact_set_state");
        }
    }
    epc_contact* const* data() const { return handles_.data(); }

  private:
    std::int64_t contacts_;
    std::vector<epc_contact*> handles_;
};

void time_handles(benchmark::State& st, const std::string& key, const epc_law* law, std::int64_t contacts) {
    const OverlapHistory& history = history_for(contacts);
    const WarmStart& warm = warm_start_for(key, law, contacts);
    const std::int64_t slots = state_size(law);
    HandleSet handles(law, history);
    handles.set_state(warm.state, slots);
    std::vector<double> force(contacts);
    epc_contact* const* contact = handles.data();
    const std::int64_t window = history.window_steps();
    std::int64_t t = 0;
    std::int32_t status = EPC_OK;
    for (auto _ : st) {
        const double* overlap = history.window(t);
        for (std::int64_t i = 0; i < contacts; ++i)
            status |= epc_contact_update(contact[i], overlap[i], &force[i], nullptr, nullptr);
        if (++t == window) {
            st.PauseTiming();
            handles.set_state(warm.state, slots);
            t = 0;
            st.ResumeTiming();
        }
    }
    benchmark::DoNotOptimize(force.data());
    if (status != EPC_OK) st.SkipWithError(epc_last_error());
    set_counters(st, contacts, traffic_of(slots, 0), warm.mix);
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parse_options(argc, argv, {10000, 100000, 1000000});
    set_history_budget(options.history_mib);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

    static std::vector<LawPtr> laws; // live for the whole run
    std::map<std::string, Traffic> bounds;
    for (const LawEntry& entry : law_catalogue()) {
        LawPtr law;
        try {
            law = create_law(entry.id);
        } catch (const std::exception& e) {
            for (std::int64_t n : options.sizes) register_error("batch/" + entry.name + "/" + std::to_string(n), e.what());
            continue;
        }
        const epc_law* raw = law.get();
        const Traffic traffic = traffic_of(state_size(raw), 0);
        for (std::int64_t n : options.sizes) {
            const std::string suffix = entry.name + "/" + std::to_string(n);
            benchmark::RegisterBenchmark(("batch/" + suffix).c_str(), [=](benchmark::State& st) {
                time_batch(st, entry.name, raw, n);
            })->Unit(benchmark::kMicrosecond);
            benchmark::RegisterBenchmark(("handle/" + suffix).c_str(), [=](benchmark::State& st) {
                time_handles(st, entry.name, raw, n);
            })->Unit(benchmark::kMicrosecond);
            bounds.emplace("bound/" + traffic.label() + "/" + std::to_string(n), traffic);
            if (const std::optional<DividerWork> work = divider_work_of(entry.name))
                benchmark::RegisterBenchmark(("floor/" + suffix).c_str(), [=](benchmark::State& st) {
                    time_floor(st, *work, traffic, n);
                })->Unit(benchmark::kMicrosecond);
        }
        laws.push_back(std::move(law));
        // The same law with one parameter set (--epc_law_parameter), timed beside its default entries.
        for (const auto& [name, value] : options.law_parameters) {
            if (!has_parameter(entry.id, name)) continue;
            char text[64];
            std::snprintf(text, sizeof text, "%g", value);
            const std::string label = entry.name + "@" + name + "=" + text;
            LawPtr variant;
            try {
                variant = create_law(entry.id, {}, {{name, value}});
            } catch (const std::exception& e) {
                std::fprintf(stderr, "--epc_law_parameter=%s=%s: %s\n", name.c_str(), text, e.what());
                return 2;
            }
            const epc_law* raw_variant = variant.get();
            for (std::int64_t n : options.sizes) {
                const std::string suffix = label + "/" + std::to_string(n);
                benchmark::RegisterBenchmark(("batch/" + suffix).c_str(), [=](benchmark::State& st) {
                    time_batch(st, label, raw_variant, n);
                })->Unit(benchmark::kMicrosecond);
                benchmark::RegisterBenchmark(("handle/" + suffix).c_str(), [=](benchmark::State& st) {
                    time_handles(st, label, raw_variant, n);
                })->Unit(benchmark::kMicrosecond);
            }
            laws.push_back(std::move(variant));
        }
    }
    for (const auto& [name, traffic] : bounds) {
        const Traffic t = traffic;
        const std::int64_t n = std::stoll(name.substr(name.rfind('/') + 1));
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { time_bound(st, t, n); })
            ->Unit(benchmark::kMicrosecond);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
