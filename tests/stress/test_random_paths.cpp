// Long random load / unload / re-load sequences on every law and every representative pair, walked in fine
// substeps by the PathWalker (finite, >= 0, monotone legs, continuous switches). Energy, the second law in the
// form a DEM host cares about:
//   - excursions δ_a → δ_b → δ_a are closed overlap cycles: their work may not be negative;
//   - at every turning point, "everything so far, then unloading to separation" is a closed cycle from a fresh
//     contact: the work put in so far must be at least the work the contact can give back.
// Tolerance 1e-5 of the loading work: the trapezoid error of 1000 substeps per leg is ~3e-7 (for Hertz,
// (b-a)²/(12N²)·ΔF' relative to the work), so only a real energy source fails it.
// Seeds are fixed (law id, pair) so a failure reproduces; EPC_STRESS_SEED shifts them for exploration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "law_test.hpp"
#include "path_walker.hpp"

namespace {

struct RandomPaths : stress::LawTest {};

constexpr int substeps = 1000;

uint64_t seed_shift() {
    const char* text = std::getenv("EPC_STRESS_SEED");
    return text ? std::strtoull(text, nullptr, 10) : 0;
}

}  // namespace

TEST_P(RandomPaths, LoadUnloadReloadSequencesKeepEveryInvariant) {
    const int paths = 12, legs = std::max(4, static_cast<int>(60 * stress::stress_scale()));
    int64_t updates = 0, switches = 0;
    double worst_jump = 0, worst_cycle = 0;
    const auto pairs = stress::representative_pairs();
    for (size_t p = 0; p < pairs.size(); ++p) {
        const auto& pair = pairs[p];
        auto law = stress::create_law(law_case(), pair);
        ASSERT_NE(law, nullptr);
        const double R = pair.effective_radius();
        const epc_law_scales s = stress::scales_of(law.get(), R);
        const double dr = stress::reference_overlap(s, R), top = s.max_overlap;
        for (int path = 0; path < paths; ++path) {
            std::mt19937_64 rng(1000003ull * law_case().id + 101ull * p + path + seed_shift());
            std::uniform_real_distribution<double> u(0.0, 1.0);
            stress::PathWalker walker(law.get(), R, law_case().name + " on " + pair.name + ", path " +
                                                        std::to_string(path) + " (seed shift " +
                                                        std::to_string(seed_shift()) + ")");
            // The rathbone unloading branch opens at δ_res with a finite stiffness A (its flat-punch term), a kink
            // that the trapezoid rule on these coarse legs (up to δ = R*) integrates with an error of order A h²;
            // the law itself cannot create energy (its unloading curve never rises above the virgin curve, checked
            // over every maximum up to R* in tests/laws), so it gets a looser integration tolerance.
            walker.energy_tolerance = law_case().id == EPC_LAW_RATHBONE ? 1e-4 : 1e-5;
            double highest = 0;
            for (int leg = 0; leg < legs && !HasFatalFailure(); ++leg) {
                const double kind = u(rng);
                double target;
                if (kind < 0.35) // anywhere from 1e-3 δ_ref up to the law's largest overlap, log-uniform
                    target = std::min(top, dr * 1e-3 * std::pow(top / (dr * 1e-3), u(rng)));
                else if (kind < 0.65) // below the maximum: unloading or re-loading
                    target = highest * u(rng);
                else if (kind < 0.75) // separation, sometimes well apart
                    target = u(rng) < 0.5 ? 0.0 : -dr * u(rng);
                else // within 1e-6 of the maximum, either side
                    target = std::min(top, highest * (1 + 1e-6 * (2 * u(rng) - 1)));
                if (u(rng) < 0.3) { // an excursion that comes back: a closed overlap cycle
                    const auto start = walker.mark();
                    walker.walk_to(target, substeps);
                    walker.walk_to(start.overlap, substeps);
                    walker.check_cycle_since(start, "excursion to " + std::to_string(target) + " m and back");
                } else {
                    walker.walk_to(target, substeps);
                }
                highest = std::max(highest, target);
                walker.check_closed_cycle_to_separation(substeps);
            }
            updates += walker.stats().updates;
            switches += walker.stats().switches;
            worst_jump = std::max(worst_jump, walker.stats().max_jump);
            worst_cycle = std::min(worst_cycle, walker.stats().min_cycle_work);
        }
    }
    std::printf("[ paths    ] %s: %lld updates, %lld branch switches located, largest jump %.2e, most negative "
                "cycle work %.2e of the loading work\n",
                law_case().name.c_str(), static_cast<long long>(updates), static_cast<long long>(switches), worst_jump,
                worst_cycle);
}

STRESS_FOR_EVERY_LAW(RandomPaths);
