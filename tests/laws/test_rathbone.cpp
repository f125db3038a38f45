// The Rathbone-type law with `calibration` 1 (the constants of 0.1.0) against the FEM those constants were
// calibrated on, on its HELD-OUT cases (not used by that fit): core/calibration/fem_data/r200_nu30.csv and
// r300_nu25.csv (CalculiX, truncated sphere on a rigid flat, small strain). The default constants (calibration 2,
// the whole-hemisphere FEM) are tested in test_rathbone_hemisphere.cpp. The law is driven
// along the FEM's own overlap path through the handle. Tolerances follow the FEM's resolution: the raw FEM force
// carries a sawtooth of up to ~1–2 % as the contact edge crosses elements (core/calibration/README.md), so loading is
// judged at 3 % raw; residual overlaps at 3 %. Unloading and re-loading are judged by their shape, each curve
// normalised by its own force at the maximum, F/F_max (what the unloading relations control), within 2 %; and in
// absolute terms, |F_law − F_FEM|/F_max,FEM, which also carries the loading error at the maximum, within 3.5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fem_csv.hpp"
#include "law_reference.hpp"

#ifndef EPC_FEM_DATA_DIR
#error "EPC_FEM_DATA_DIR must name core/calibration/fem_data"
#endif

namespace {

using epc_test::FemCase;
using epc_test::FemPoint;

FemCase read_case(const std::string& name) { return epc_test::read_fem_case(name); }

// Where the FEM unloading force reaches zero: the last two loaded points extrapolated to F = 0.
double linear_residual_overlap(const std::vector<FemPoint>& unloading) {
    for (size_t k = 1; k < unloading.size(); ++k)
        if (unloading[k].force <= 0.0 && k >= 2) {
            const FemPoint& a = unloading[k - 2];
            const FemPoint& b = unloading[k - 1];
            const double zero = b.overlap - b.force * (a.overlap - b.overlap) / (a.force - b.force);
            return std::max(zero, unloading[k].overlap);
        }
    return NAN;
}

void check_held_out_case(const std::string& file) {
    const FemCase fem = read_case(file);
    ASSERT_EQ(fem.header.at("role"), "holdout") << file;
    const double E = fem.number("E_Pa"), nu = fem.number("nu"), sy = fem.number("sigma_y_Pa"), R = fem.number("R_m");
    lawref::Pair flat{{E, nu, sy}, true, {0, 0, 0}};
    auto law = lawref::make_law(EPC_LAW_RATHBONE, flat, {1.0});  // calibration 1
    auto contact = lawref::make_contact(law.get(), R);
    const double dy = lawref::scales(law.get(), R).yield_overlap;
    EXPECT_NEAR(dy, fem.number("delta_y_m"), 1e-9 * dy);  // the FEM and the law agree on Eq. 2

    double worst_loading = 0, worst_unloading = 0, worst_reloading = 0, cycle_max = 0, law_max = 0;
    double worst_unloading_shape = 0, worst_reloading_shape = 0;
    std::map<int, std::vector<FemPoint>> unloading_of_cycle;
    std::map<int, double> law_residual_of_cycle;
    double previous_law_force = 0, previous_overlap = 0;
    for (const FemPoint& p : fem.points) {
        double force = 0;
        ASSERT_EQ(epc_contact_update(contact.get(), p.overlap, &force, nullptr, nullptr), EPC_OK) << epc_last_error();
        if (p.phase == "loading") {
            if (p.overlap >= dy && p.force > 0) worst_loading = std::max(worst_loading, std::fabs(force / p.force - 1));
            cycle_max = std::max(cycle_max, p.force);
            law_max = std::max(law_max, force);
        } else if (p.phase == "unloading") {
            worst_unloading = std::max(worst_unloading, std::fabs(force - p.force) / cycle_max);
            worst_unloading_shape = std::max(worst_unloading_shape, std::fabs(force / law_max - p.force / cycle_max));
            unloading_of_cycle[p.cycle].push_back(p);
            // The law's opening point: where its force first reaches 0 on this unloading.
            if (force == 0.0 && previous_law_force > 0.0 && !law_residual_of_cycle.count(p.cycle)) {
                double lo = p.overlap, hi = previous_overlap;  // bisect on a scratch copy of the state
                std::vector<double> s(3);
                epc_contact_get_state(contact.get(), s.data(), 3);
                auto scratch = lawref::make_contact(law.get(), R);
                for (int it = 0; it < 100; ++it) {
                    const double mid = 0.5 * (lo + hi);
                    epc_contact_set_state(scratch.get(), s.data(), 3);
                    double f = 0;
                    epc_contact_update(scratch.get(), mid, &f, nullptr, nullptr);
                    (f > 0 ? hi : lo) = mid;
                }
                law_residual_of_cycle[p.cycle] = 0.5 * (lo + hi);
            }
        } else if (p.phase == "reloading") {
            worst_reloading = std::max(worst_reloading, std::fabs(force - p.force) / cycle_max);
            worst_reloading_shape = std::max(worst_reloading_shape, std::fabs(force / law_max - p.force / cycle_max));
        }
        previous_law_force = force;
        previous_overlap = p.overlap;
    }
    EXPECT_LE(worst_loading, 0.03) << file;
    EXPECT_LE(worst_unloading_shape, 0.02) << file;
    EXPECT_LE(worst_reloading_shape, 0.02) << file;
    EXPECT_LE(worst_unloading, 0.035) << file;
    EXPECT_LE(worst_reloading, 0.035) << file;
    int full_unloadings = 0;
    for (const auto& [cycle, unloading] : unloading_of_cycle) {
        const double fem_residual = linear_residual_overlap(unloading);
        if (std::isnan(fem_residual)) continue;  // a partial unloading
        ASSERT_TRUE(law_residual_of_cycle.count(cycle)) << file << " cycle " << cycle;
        EXPECT_NEAR(law_residual_of_cycle[cycle], fem_residual, 0.03 * fem_residual) << file << " cycle " << cycle;
        ++full_unloadings;
    }
    EXPECT_GE(full_unloadings, 3) << file;
    std::printf("%s: loading max %.2f%%; unloading shape %.2f%% / absolute %.2f%%; re-loading shape %.2f%% / "
                "absolute %.2f%% of F_max; %d residual overlaps within 3%%\n",
                file.c_str(), 100 * worst_loading, 100 * worst_unloading_shape, 100 * worst_unloading,
                100 * worst_reloading_shape, 100 * worst_reloading, full_unloadings);
}

}  // namespace

TEST(RathboneAgainstFem, HeldOutCaseE200Nu030) { check_held_out_case("r200_nu30.csv"); }
TEST(RathboneAgainstFem, HeldOutCaseE300Nu025) { check_held_out_case("r300_nu25.csv"); }

TEST(Rathbone, IsHertzUpToYieldAndC1There) {  // calibration 1: Hertz below yield (set 2 adds a finite-sphere term)
    auto law = lawref::make_law(EPC_LAW_RATHBONE, lawref::steel_on_flat(), {1.0});
    const double R = 5e-3, dy = lawref::scales(law.get(), R).yield_overlap;
    const double Es = 210e9 / (1 - 0.09);
    auto c = lawref::make_contact(law.get(), R);
    for (double x : {0.1, 0.5, 1.0}) {
        double f, k;
        ASSERT_EQ(epc_contact_update(c.get(), x * dy, &f, &k, nullptr), EPC_OK);
        const double hertz = 4.0 / 3.0 * Es * std::sqrt(R) * std::pow(x * dy, 1.5);
        EXPECT_NEAR(f, hertz, 1e-12 * hertz);
    }
    double f1, k1, f2, k2;
    auto a = lawref::make_contact(law.get(), R);
    epc_contact_update(a.get(), dy, &f1, &k1, nullptr);
    epc_contact_update(a.get(), dy * (1 + 1e-9), &f2, &k2, nullptr);
    EXPECT_NEAR(k2 / k1, 1.0, 1e-8);  // slope continuous at yield (the rational form is C¹ at x = 1)
}
