// The yield onset: maxima exactly at, one ulp below and one ulp above δ_y (and 1e-9 away), then unloading to
// separation. What must hold for any law that yields:
//   - below δ_y the contact has not yielded: the loading branch is ELASTIC;
//   - the unloading curve depends continuously on the maximum: maxima a few ulps apart give the same unloading
//     forces to round-off, maxima 1e-9 apart to ~1e-9 (a fitted residual overlap that does not vanish at δ_y
//     would show here as a jump);
//   - unloading from a maximum within an ulp of δ_y retraces the virgin loading curve (it barely yielded);
//   - every step passes the PathWalker invariants (monotone, continuous at switches, no energy created).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "law_test.hpp"
#include "path_walker.hpp"

namespace {

struct YieldOnset : stress::LawTest {};

constexpr int substeps = 1000;
const std::vector<double> probes = {1e-3, 0.1, 0.25, 0.5, 0.75, 0.9, 0.999}; // × δ_y, on the way down

struct Unloading {
    double maximum;
    int32_t loading_branch;
    std::vector<double> forces; // at probes × δ_y
};

Unloading load_and_unload(const epc_law* law, double R, double maximum, double dy, const std::string& label) {
    stress::PathWalker walker(law, R, label);
    const auto fresh = walker.mark();
    walker.walk_to(maximum, substeps);
    Unloading u{maximum, walker.branch(), {}};
    for (auto it = probes.rbegin(); it != probes.rend(); ++it) {
        const double target = *it * dy;
        walker.walk_to(target, static_cast<int>(substeps * (walker.overlap() - target) / maximum) + 1);
        u.forces.push_back(walker.force());
    }
    walker.walk_to(0.0, substeps);
    walker.check_cycle_since(fresh, "fresh → maximum near δ_y → separation");
    EXPECT_EQ(walker.force(), 0.0);
    return u;
}

}  // namespace

TEST_P(YieldOnset, MaximaAtJustBelowAndJustAboveTheYieldOverlap) {
    int laws_with_yield = 0;
    for (const auto& pair : stress::representative_pairs()) {
        auto law = stress::create_law(law_case(), pair);
        ASSERT_NE(law, nullptr);
        const double R = pair.effective_radius();
        const epc_law_scales s = stress::scales_of(law.get(), R);
        if (!(s.yield_overlap > 0)) continue;
        ++laws_with_yield;
        const double dy = s.yield_overlap;
        const double up = std::numeric_limits<double>::infinity();
        const std::vector<double> maxima = {std::nextafter(std::nextafter(dy, 0), 0), std::nextafter(dy, 0), dy,
                                            std::nextafter(dy, up), std::nextafter(std::nextafter(dy, up), up)};
        std::vector<Unloading> runs;
        for (double m : maxima) runs.push_back(load_and_unload(law.get(), R, m, dy, law_case().name + " on " + pair.name));
        const Unloading below = load_and_unload(law.get(), R, dy * (1 - 1e-9), dy, law_case().name + " on " + pair.name);
        const Unloading above = load_and_unload(law.get(), R, dy * (1 + 1e-9), dy, law_case().name + " on " + pair.name);
        if (HasFailure()) return;
        EXPECT_EQ(runs[1].loading_branch, EPC_BRANCH_ELASTIC) << pair.name << ": yielded below δ_y";
        EXPECT_EQ(below.loading_branch, EPC_BRANCH_ELASTIC) << pair.name << ": yielded below δ_y";

        // The virgin loading curve at the probes, from fresh contacts.
        std::vector<double> virgin;
        for (double p : probes) {
            auto fresh = stress::create_contact(law.get(), R);
            double f = -1;
            ASSERT_EQ(epc_contact_update(fresh.get(), p * dy, &f, nullptr, nullptr), EPC_OK);
            virgin.push_back(f);
        }
        for (size_t j = 0; j < probes.size(); ++j) {
            const size_t k = probes.size() - 1 - j; // runs store forces from the top down
            for (const auto& r : runs)
                EXPECT_NEAR(r.forces[k], virgin[j], 1e-9 * virgin[j])
                    << pair.name << ": unloading from " << r.maximum << " m (δ_y = " << dy << " m) at " << probes[j]
                    << " δ_y does not retrace the loading curve";
            EXPECT_NEAR(below.forces[k], virgin[j], 1e-9 * virgin[j]) << pair.name << " at " << probes[j] << " δ_y";
            EXPECT_NEAR(above.forces[k], virgin[j], 1e-6 * virgin[j])
                << pair.name << ": unloading from (1 + 1e-9) δ_y is not continuous with the elastic curve at "
                << probes[j] << " δ_y";
        }
    }
    if (laws_with_yield == 0) GTEST_SKIP() << law_case().name << " does not yield (epc_law_scales.yield_overlap = 0)";
}

// Re-loading after an unload from just above δ_y: the contact passes its maximum again and carries on along the
// loading curve; switches at the maximum must be continuous (checked by the walker).
TEST_P(YieldOnset, ReloadingThroughAMaximumOneUlpAboveYield) {
    const auto pair = stress::steel_on_flat();
    auto law = stress::create_law(law_case(), pair);
    ASSERT_NE(law, nullptr);
    const double R = pair.effective_radius();
    const epc_law_scales s = stress::scales_of(law.get(), R);
    if (!(s.yield_overlap > 0)) GTEST_SKIP() << law_case().name << " does not yield";
    const double dy = s.yield_overlap, top = std::nextafter(dy, 2 * dy);
    stress::PathWalker walker(law.get(), R, law_case().name + ", reload through δ_y + 1 ulp");
    walker.walk_to(top, substeps);
    const auto at_top = walker.mark();
    walker.walk_to(0.5 * dy, substeps);
    walker.walk_to(top, substeps);
    walker.check_cycle_since(at_top, "δ_y+ulp → δ_y/2 → δ_y+ulp");
    // Chatter one ulp around the maximum, then carry on to 3 δ_y.
    for (int i = 0; i < 100; ++i) walker.step(i % 2 ? top : std::nextafter(top, 0));
    walker.walk_to(3 * dy, substeps);
    walker.walk_to(0.0, substeps);
    walker.check_closed_cycle_to_separation(substeps);
    EXPECT_GT(walker.stats().switches, 0);
}

STRESS_FOR_EVERY_LAW(YieldOnset);
