// The scalar and the vector batch kernel side by side, in one run: every law of the catalogue through
// epc_batch_update with EPCONTACT_BATCH_KERNEL = scalar, sse4, avx2 and avx512 (a level the CPU lacks runs the
// best one below it: the heading says what the CPU has), on the overlap histories of history.hpp (random branch
// order); the bandwidth bound of each law's traffic (bandwidth_bound.hpp); the plain Hertz loop a user would write
// inline, compiled for this CPU (plain_hertz.c); the effects the vector kernel runs (damping, the tangential spring,
// both, adhesion JKR and DMT; adhesion with catalogue.cpp's surface energy) on every law with a vector kernel, at every level, with each effect's extra time over its bare law; and two
// threads on disjoint halves of 10⁶ contacts against one thread on all of them (wall time). Names:
//   batch/<law>/<contacts>/<level>   batch/<law>+<effects>/<contacts>/<level>   bound/<traffic>/<contacts>
//   plain/hertz/<contacts>   threads/<law>/<contacts>/<threads>
// After the runs (medians of --benchmark_repetitions, default 5) it prints one table: ns per contact per level,
// vector / scalar speed-up, fraction of the bandwidth bound (bound time / kernel time, best level), the effects'
// extra time over the bare law (scalar and best level, and their ratio), and the ratios to the plain loop and of the
// two threads.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bench_common.hpp"
#include "catalogue.hpp"
#include "fixtures.hpp"
#include "options.hpp"
#include "plain_hertz.h"

using namespace epc_bench;

namespace {

const char* const levels[] = {"scalar", "sse4", "avx2", "avx512"};
const char* const vector_laws[] = {"hertz",        "rathbone", "thornton",     "walton_braun",
                                    "luding",       "brake",    "kogut_etsion", "jackson_green"};

// The effect combinations the vector kernel runs, by the suffix of their benchmark name.
struct EffectCombo {
    const char* suffix;
    std::int32_t effects;
    std::int32_t adhesion_model = 0;
};
const EffectCombo effect_combos[] = {{"+damping", EPC_EFFECT_DAMPING},
                                     {"+tangential", EPC_EFFECT_TANGENTIAL},
                                     {"+damping+tangential", EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL},
                                     {"+adhesion", EPC_EFFECT_ADHESION},
                                     {"+adhesion_dmt", EPC_EFFECT_ADHESION, EPC_ADHESION_DMT}};

bool has_vector_kernel(const std::string& law) {
    for (const char* name : vector_laws)
        if (law == name) return true;
    return false;
}
constexpr std::int64_t thread_contacts = 1000000;

void time_level(benchmark::State& st, const std::string& law_name, const epc_law* law, std::int64_t n,
                const char* level) {
    setenv("EPCONTACT_BATCH_KERNEL", level, 1);
    time_batch(st, law_name, law, n);
    unsetenv("EPCONTACT_BATCH_KERNEL");
}

void time_plain_hertz(benchmark::State& st, const epc_law* hertz, std::int64_t n) {
    const OverlapHistory& history = history_for(n);
    epc_law_scales scales{};
    scales.struct_size = sizeof scales;
    check(epc_law_scales_get(hertz, history.radius()[0], &scales), "epc_law_scales_get");
    std::vector<double> force(static_cast<std::size_t>(n));
    std::int64_t t = 0;
    for (auto _ : st) {
        epc_bench_plain_hertz(n, history.window(t), history.radius(), scales.effective_modulus, force.data());
        benchmark::ClobberMemory();
        if (++t == history.window_steps()) t = 0;
    }
    set_counters(st, n, traffic_of(0, 0), BranchMix{});
}

// `threads` threads each update a disjoint, contiguous share of the contacts (the header's thread rules: one law,
// disjoint arrays), one epc_batch_update per thread and step; the threads are started per step, which costs both
// variants alike (tens of microseconds against milliseconds per step).
void time_threads(benchmark::State& st, const std::string& law_name, const epc_law* law, std::int64_t n, int threads) {
    const OverlapHistory& history = history_for(n);
    const WarmStart& warm = warm_start_for(law_name, law, n);
    const std::int64_t slots = state_size(law);
    std::vector<double> state = warm.state, force(static_cast<std::size_t>(n));
    std::int64_t t = 0;
    std::int32_t status[8] = {};
    for (auto _ : st) {
        std::vector<std::thread> pool;
        for (int k = 0; k < threads; ++k) {
            pool.emplace_back([&, k] {
                const std::int64_t first = n * k / threads, last = n * (k + 1) / threads;
                epc_batch b;
                epc_batch_init(&b);
                b.count = last - first;
                b.overlap = history.window(t) + first;
                b.effective_radius = history.radius() + first;
                b.state = slots > 0 ? state.data() + first : nullptr;
                b.state_slot_stride = n;
                b.state_contact_stride = 1;
                b.force = force.data() + first;
                status[k] |= epc_batch_update(law, &b);
            });
        }
        for (auto& thread : pool) thread.join();
        if (++t == history.window_steps()) {
            st.PauseTiming();
            state = warm.state;
            t = 0;
            st.ResumeTiming();
        }
    }
    for (int k = 0; k < threads; ++k)
        if (status[k] != EPC_OK) st.SkipWithError(epc_last_error());
    set_counters(st, n, traffic_of(slots, 0), warm.mix);
}

// Collects the medians (ns per contact; CPU time, wall time for the thread runs) while printing as usual.
class MedianReporter : public benchmark::ConsoleReporter {
  public:
    std::map<std::string, double> ns_per_contact;
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.error_occurred || (run.run_type == Run::RT_Aggregate && run.aggregate_name != "median")) continue;
            const auto contacts = run.counters.find("contacts");
            if (contacts == run.counters.end()) continue;
            std::string name = run.run_name.str();
            if (const auto suffix = name.find("/real_time"); suffix != std::string::npos) name.erase(suffix);
            const bool wall = name.rfind("threads/", 0) == 0;
            const double seconds = (wall ? run.GetAdjustedRealTime() : run.GetAdjustedCPUTime()) /
                                   benchmark::GetTimeUnitMultiplier(run.time_unit);
            ns_per_contact[name] = seconds * 1e9 / contacts->second;
        }
        ConsoleReporter::ReportRuns(runs);
    }
};

double lookup(const std::map<std::string, double>& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? 0.0 : it->second;
}

void print_table(const std::map<std::string, double>& ns, const std::vector<LawEntry>& laws,
                 const std::vector<std::int64_t>& sizes) {
    __builtin_cpu_init();
    std::printf("\nCPU: sse4.2 %d, avx2 %d, avx512f %d (a level the CPU lacks runs the best one below it)\n",
                __builtin_cpu_supports("sse4.2") ? 1 : 0, __builtin_cpu_supports("avx2") ? 1 : 0,
                __builtin_cpu_supports("avx512f") ? 1 : 0);
    for (std::int64_t n : sizes) {
        const std::string count = std::to_string(n);
        std::printf("\n%lld contacts, batched, medians, ns per contact\n", static_cast<long long>(n));
        std::printf("| law | scalar | sse4 | avx2 | avx512 | scalar / best | bound | of the bound (scalar) | of the bound (best) |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|\n");
        for (const LawEntry& law : laws) {
            double v[4], best = 0;
            for (int l = 0; l < 4; ++l) {
                v[l] = lookup(ns, "batch/" + law.name + "/" + count + "/" + levels[l]);
                if (v[l] > 0 && (best == 0 || v[l] < best)) best = v[l];
            }
            const double bound = lookup(ns, "bound/" + traffic_of(law.state_size, 0).label() + "/" + count);
            std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.0f %% | %.0f %% |\n", law.name.c_str(), v[0],
                        v[1], v[2], v[3], best > 0 ? v[0] / best : 0.0, bound, v[0] > 0 ? 100.0 * bound / v[0] : 0.0,
                        best > 0 ? 100.0 * bound / best : 0.0);
        }
        const double plain = lookup(ns, "plain/hertz/" + count);
        const double hertz = lookup(ns, "batch/hertz/" + count + "/avx512");
        const double hertz_scalar = lookup(ns, "batch/hertz/" + count + "/scalar");
        std::printf("\nplain Hertz loop (-O3 -march=native -fno-math-errno, no validation): %.2f ns/contact; "
                    "library hertz batch (best level) / plain loop: %.2f (scalar: %.2f)\n",
                    plain, plain > 0 ? hertz / plain : 0.0, plain > 0 ? hertz_scalar / plain : 0.0);
        const double rathbone = lookup(ns, "batch/rathbone/" + count + "/avx512");
        std::printf("rathbone / hertz, best level: %.2f\n", hertz > 0 ? rathbone / hertz : 0.0);
        std::printf("\n%lld contacts, batched, medians, ns per contact: effects; extra = the variant's time minus its "
                    "bare law's at the same level\n", static_cast<long long>(n));
        std::printf("| variant | scalar | sse4 | avx2 | avx512 | scalar / best | extra, scalar | extra, best | "
                    "extra scalar / extra best |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|\n");
        for (const char* law : vector_laws)
            for (const EffectCombo& combo : effect_combos) {
                double v[4], bare[4], best = 0, best_bare = 0;
                for (int l = 0; l < 4; ++l) {
                    v[l] = lookup(ns, std::string("batch/") + law + combo.suffix + "/" + count + "/" + levels[l]);
                    bare[l] = lookup(ns, std::string("batch/") + law + "/" + count + "/" + levels[l]);
                    if (v[l] > 0 && (best == 0 || v[l] < best)) {
                        best = v[l];
                        best_bare = bare[l];
                    }
                }
                const double extra_scalar = v[0] - bare[0], extra_best = best - best_bare;
                std::printf("| %s%s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", law, combo.suffix, v[0],
                            v[1], v[2], v[3], best > 0 ? v[0] / best : 0.0, extra_scalar, extra_best,
                            extra_best > 0 ? extra_scalar / extra_best : 0.0);
            }
    }
    std::printf("\n%lld contacts, wall time per contact, best level\n", static_cast<long long>(thread_contacts));
    std::printf("| law | 1 thread | 2 threads | speed-up |\n|---|---|---|---|\n");
    for (const char* law : vector_laws) {
        const std::string base = std::string("threads/") + law + "/" + std::to_string(thread_contacts) + "/";
        const double one = lookup(ns, base + "1"), two = lookup(ns, base + "2");
        std::printf("| %s | %.2f | %.2f | %.2f |\n", law, one, two, two > 0 ? one / two : 0.0);
    }
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parse_options(argc, argv, {100000});
    set_history_budget(options.history_mib);
    std::vector<char*> args(argv, argv + argc);
    bool repetitions = false;
    for (int i = 1; i < argc; ++i) repetitions |= std::strncmp(argv[i], "--benchmark_repetitions", 23) == 0;
    static char reps[] = "--benchmark_repetitions=5", aggregates[] = "--benchmark_report_aggregates_only=true";
    if (!repetitions) {
        args.push_back(reps);
        args.push_back(aggregates);
    }
    int count = static_cast<int>(args.size());
    benchmark::Initialize(&count, args.data());
    if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;

    static std::vector<LawPtr> handles;
    const std::vector<LawEntry> laws = law_catalogue();
    std::map<std::string, Traffic> bounds;
    for (const LawEntry& entry : laws) {
        LawPtr law = create_law(entry.id);
        const epc_law* raw = law.get();
        for (std::int64_t n : options.sizes) {
            for (const char* level : levels)
                benchmark::RegisterBenchmark(("batch/" + entry.name + "/" + std::to_string(n) + "/" + level).c_str(),
                                             [=](benchmark::State& st) { time_level(st, entry.name, raw, n, level); })
                    ->Unit(benchmark::kMicrosecond);
            const Traffic traffic = traffic_of(entry.state_size, 0);
            bounds.emplace("bound/" + traffic.label() + "/" + std::to_string(n), traffic);
            if (entry.name == "hertz")
                benchmark::RegisterBenchmark(("plain/hertz/" + std::to_string(n)).c_str(),
                                             [=](benchmark::State& st) { time_plain_hertz(st, raw, n); })
                    ->Unit(benchmark::kMicrosecond);
        }
        if (has_vector_kernel(entry.name))
            for (const EffectCombo& combo : effect_combos) {
                LawPtr with_effects =
                    create_law(entry.id, EffectChoice{combo.effects, EPC_ROLLING_EPSD, combo.adhesion_model});
                const epc_law* effect_law = with_effects.get();
                const std::string variant = entry.name + combo.suffix;
                for (std::int64_t n : options.sizes)
                    for (const char* level : levels)
                        benchmark::RegisterBenchmark(("batch/" + variant + "/" + std::to_string(n) + "/" + level).c_str(),
                                                     [=](benchmark::State& st) {
                                                         time_level(st, variant, effect_law, n, level);
                                                     })
                            ->Unit(benchmark::kMicrosecond);
                handles.push_back(std::move(with_effects));
            }
        if (has_vector_kernel(entry.name))
            for (int threads : {1, 2})
                benchmark::RegisterBenchmark(
                    ("threads/" + entry.name + "/" + std::to_string(thread_contacts) + "/" + std::to_string(threads)).c_str(),
                    [=](benchmark::State& st) { time_threads(st, entry.name, raw, thread_contacts, threads); })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
        handles.push_back(std::move(law));
    }
    for (const auto& [name, traffic] : bounds) {
        const Traffic t = traffic;
        const std::int64_t n = std::stoll(name.substr(name.rfind('/') + 1));
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) { time_bound(st, t, n); })
            ->Unit(benchmark::kMicrosecond);
    }
    MedianReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    print_table(reporter.ns_per_contact, laws, options.sizes);
    benchmark::Shutdown();
    return 0;
}
