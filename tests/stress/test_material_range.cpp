// Materials over the range DEM meets: E/σ_y from 10 (soft polymers, lead) to 1e5 (hard brittle-ish metals),
// ν from 0 to 0.499, on a rigid flat, against an identical sphere and against a sphere 1000 times stiffer and larger.
// For each: the scales match the header's closed forms, and a load/unload ladder up to the law's range keeps
// every PathWalker invariant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "law_test.hpp"
#include "path_walker.hpp"

namespace {

struct MaterialRange : stress::LawTest {};

// E* and p_y from the header's definitions, written out independently of the library.
double effective_modulus(const stress::PairCase& p) {
    double c = (1 - p.body1.nu * p.body1.nu) / p.body1.E;
    if (!p.flat) c += (1 - p.body2.nu * p.body2.nu) / p.body2.E;
    return 1 / c;
}
double yield_pressure(const stress::PairCase& p) {
    const double p1 = 1.295 * std::exp(0.736 * p.body1.nu) * p.body1.sigma_y;
    if (p.flat) return p1;
    return std::min(p1, 1.295 * std::exp(0.736 * p.body2.nu) * p.body2.sigma_y);
}

}  // namespace

TEST_P(MaterialRange, ScalesAndLadderFromEOverSigmaY10To1e5) {
    int64_t updates = 0;
    double smallest_ratio = 1, largest_ratio = 0;
    for (const auto& pair : stress::material_grid()) {
        auto law = stress::create_law(law_case(), pair);
        ASSERT_NE(law, nullptr);
        const double R = pair.effective_radius();
        const epc_law_scales s = stress::scales_of(law.get(), R);
        const double Es = effective_modulus(pair);
        EXPECT_NEAR(s.effective_modulus, Es, 1e-14 * Es) << pair.name;
        if (s.yield_pressure > 0) {
            const double py = yield_pressure(pair), dy = R * std::pow(M_PI * py / (2 * Es), 2);
            EXPECT_NEAR(s.yield_pressure, py, 1e-14 * py) << pair.name;
            EXPECT_NEAR(s.yield_overlap, dy, 1e-13 * dy) << pair.name;
            EXPECT_NEAR(s.yield_force, 4.0 / 3.0 * Es * std::sqrt(R) * std::pow(dy, 1.5), 1e-12 * s.yield_force)
                << pair.name;
            smallest_ratio = std::min(smallest_ratio, dy / R);
            largest_ratio = std::max(largest_ratio, dy / R);
        }
        const double dr = stress::reference_overlap(s, R), top = s.max_overlap;
        stress::PathWalker walker(law.get(), R, law_case().name + " on " + pair.name);
        walker.energy_tolerance = 1e-5;
        const auto fresh = walker.mark();
        // Loading ladder: up to each level, unload to a third, re-load past it; then open fully.
        for (double level : {0.5, 1.0, 1.9, 2.0, 5.0, 20.0, 100.0, 1000.0, 1e4}) {
            const double d = std::min(level * dr, top);
            walker.walk_to(d, 400);
            const auto at_level = walker.mark();
            walker.walk_to(d / 3, 400);
            walker.walk_to(d, 400);
            walker.check_cycle_since(at_level, "unload to a third and back");
            walker.check_closed_cycle_to_separation(400);
            if (HasFatalFailure() || d == top) break;
        }
        walker.walk_to(top, 400);
        walker.walk_to(-dr, 400);
        walker.walk_to(0.0, 1);
        walker.check_cycle_since(fresh, "fresh → the law's largest overlap → apart → touching");
        updates += walker.stats().updates;
    }
    std::printf("[ materials] %s: %zu pairs, %lld updates", law_case().name.c_str(), stress::material_grid().size(),
                static_cast<long long>(updates));
    if (largest_ratio > 0) std::printf(", delta_y/R* from %.3g to %.3g", smallest_ratio, largest_ratio);
    std::printf("\n");
}

STRESS_FOR_EVERY_LAW(MaterialRange);
