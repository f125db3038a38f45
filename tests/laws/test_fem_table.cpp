// fem_table (law id 9) against the FEM it interpolates and against FEM it has never seen, through the public C
// header only. References are independent of the law's code: the raw CalculiX CSVs of core/calibration/fem_data
// (read here), Hertz's closed form, and the invariants (continuity, monotone loading, energy).
//
//  (1) FIT cases (in the table): the law reproduces its own data up to the table's smoothing and interpolation.
//      The table holds the sawtooth-free FEM trend (the raw force carries an element-crossing sawtooth of rms
//      0.5–0.8 %, single points to 2–3 %, core/calibration/README.md), so loading is judged by the rms over
//      1–100 δ_y (≤ 1 %) and the largest single point (≤ 2.5 %, the sawtooth); residual overlap ≤ 2 %; unloading
//      shape F/F_max ≤ 1.5 % of F_max.
//  (2) HELD-OUT cases r200_nu30 and r300_nu25 (role holdout, not read by make_fem_table.py): the same measures,
//      printed; tolerances: loading rms ≤ 1.2 % and max ≤ 3.5 % (raw FEM, x up to 104 where the last point lies
//      beyond the table's 100 δ_y and the sawtooth is largest: make_fem_table.py measured 2.9 % / 2.1 %), residual
//      overlap ≤ 2 % (measured 0.9 % / 0.7 %: the FEM's own resolution is 0.3–0.5 %), unloading and re-loading shape
//      ≤ 2 % of F_max, absolute (carrying the loading error at δ_max) ≤ 3.5 % — the same bounds as rathbone's held-out
//      test, so the two laws are held to one standard.
//  (3) Hertz exactly below yield, C¹ at yield, continuity at δ_max, monotone loading, energy over cycles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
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

// Where the FEM unloading force reaches zero. The force near δ_res behaves like (δ − δ_res)^n with n ≈ 1.3–1.5, so
// a straight line through the last two loaded points is biased (by up to 3–4 % of δ_res at 5 δ_y); instead, as
// fem_data_io.residual_from_tail does: F^{1/n} through the two smallest-overlap loaded points is extrapolated to 0,
// n from the local exponent of the three smallest (iterated, clipped to [1, 1.6]), bracketed below by the largest
// zero-force point.
double fem_residual_overlap(const std::vector<FemPoint>& unloading) {
    double peak = 0;
    for (const FemPoint& p : unloading) peak = std::max(peak, p.force);
    std::vector<std::pair<double, double>> loaded;
    double zero = -HUGE_VAL;
    for (const FemPoint& p : unloading) {
        if (p.force > 1e-6 * peak) loaded.push_back({p.overlap, p.force});
        else zero = std::max(zero, p.overlap);
    }
    if (zero == -HUGE_VAL || loaded.size() < 3) return NAN;  // a partial unloading
    std::sort(loaded.begin(), loaded.end());
    const auto [d1, F1] = loaded[0];
    const auto [d2, F2] = loaded[1];
    const auto [d3, F3] = loaded[2];
    double n = 1.3, dr = 0;
    for (int it = 0; it < 50; ++it) {
        const double a1 = std::pow(F1, 1 / n), a2 = std::pow(F2, 1 / n);
        dr = d1 - a1 * (d2 - d1) / (a2 - a1);
        if (d3 - dr <= 0 || d2 - dr <= 0) break;
        const double next = std::clamp(std::log(F3 / F2) / std::log((d3 - dr) / (d2 - dr)), 1.0, 1.6);
        if (std::fabs(next - n) < 1e-6) break;
        n = next;
    }
    const double a1 = std::pow(F1, 1 / n), a2 = std::pow(F2, 1 / n);
    dr = d1 - a1 * (d2 - d1) / (a2 - a1);
    return std::max(dr, zero);
}

struct Errors {
    double loading_max = 0, loading_rms = 0, unloading = 0, unloading_shape = 0, reloading = 0, reloading_shape = 0,
           residual = 0;
    int residuals = 0;
};

// Drives the law along the FEM's own overlap path and compares every point.
Errors compare(const std::string& file, const std::string& role) {
    const FemCase fem = read_case(file);
    EXPECT_EQ(fem.header.at("role"), role) << file;
    const double E = fem.number("E_Pa"), nu = fem.number("nu"), sy = fem.number("sigma_y_Pa"), R = fem.number("R_m");
    lawref::Pair flat{{E, nu, sy}, true, {0, 0, 0}};
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, flat);
    auto contact = lawref::make_contact(law.get(), R);
    const double dy = lawref::scales(law.get(), R).yield_overlap;
    EXPECT_NEAR(dy, fem.number("delta_y_m"), 1e-9 * dy);  // the FEM and the law agree on Eq. 2

    Errors e;
    double cycle_max = 0, law_max = 0, sum2 = 0;
    int n_loading = 0;
    std::map<int, std::vector<FemPoint>> unloading_of_cycle;
    std::map<int, double> law_residual_of_cycle;
    double previous_law_force = 0, previous_overlap = 0;
    for (const FemPoint& p : fem.points) {
        std::vector<double> state_before = lawref::get_state(law.get(), contact.get());
        double force = 0;
        EXPECT_EQ(epc_contact_update(contact.get(), p.overlap, &force, nullptr, nullptr), EPC_OK) << epc_last_error();
        if (p.phase == "loading") {
            if (p.overlap >= dy && p.force > 0) {
                const double rel = std::fabs(force / p.force - 1);
                e.loading_max = std::max(e.loading_max, rel);
                sum2 += rel * rel;
                ++n_loading;
            }
            cycle_max = std::max(cycle_max, p.force);
            law_max = std::max(law_max, force);
        } else if (p.phase == "unloading") {
            e.unloading = std::max(e.unloading, std::fabs(force - p.force) / cycle_max);
            e.unloading_shape = std::max(e.unloading_shape, std::fabs(force / law_max - p.force / cycle_max));
            unloading_of_cycle[p.cycle].push_back(p);
            // The law's opening point: bisection on a scratch contact from the state before this step.
            if (force == 0.0 && previous_law_force > 0.0 && !law_residual_of_cycle.count(p.cycle)) {
                double lo = p.overlap, hi = previous_overlap;
                auto scratch = lawref::make_contact(law.get(), R);
                for (int it = 0; it < 100; ++it) {
                    const double mid = 0.5 * (lo + hi);
                    lawref::set_state(scratch.get(), state_before);
                    (lawref::force_at(scratch.get(), mid) > 0 ? hi : lo) = mid;
                }
                law_residual_of_cycle[p.cycle] = 0.5 * (lo + hi);
            }
        } else if (p.phase == "reloading") {
            e.reloading = std::max(e.reloading, std::fabs(force - p.force) / cycle_max);
            e.reloading_shape = std::max(e.reloading_shape, std::fabs(force / law_max - p.force / cycle_max));
        }
        previous_law_force = force;
        previous_overlap = p.overlap;
    }
    e.loading_rms = n_loading ? std::sqrt(sum2 / n_loading) : 0.0;
    for (const auto& [cycle, unloading] : unloading_of_cycle) {
        const double fem_residual = fem_residual_overlap(unloading);
        if (std::isnan(fem_residual)) continue;  // a partial unloading
        EXPECT_TRUE(law_residual_of_cycle.count(cycle)) << file << " cycle " << cycle;
        if (!law_residual_of_cycle.count(cycle)) continue;
        e.residual = std::max(e.residual, std::fabs(law_residual_of_cycle[cycle] / fem_residual - 1));
        ++e.residuals;
    }
    std::printf("fem_table vs %s (%s): loading max %.2f%% rms %.2f%%; residual overlap max %.2f%% (%d unloadings); "
                "unloading shape %.2f%% / absolute %.2f%% of F_max; re-loading shape %.2f%% / absolute %.2f%%\n",
                file.c_str(), role.c_str(), 100 * e.loading_max, 100 * e.loading_rms, 100 * e.residual, e.residuals,
                100 * e.unloading_shape, 100 * e.unloading, 100 * e.reloading_shape, 100 * e.reloading);
    return e;
}

}  // namespace

TEST(FemTableCatalogue, IdNameAndState) {
    EXPECT_EQ(EPC_LAW_FEM_TABLE, 9);
    int32_t id = 0;
    ASSERT_EQ(epc_law_from_name("fem_table", &id), EPC_OK);
    EXPECT_EQ(id, EPC_LAW_FEM_TABLE);
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, lawref::steel_on_flat());
    int64_t size = 0;
    ASSERT_EQ(epc_law_state_size(law.get(), &size), EPC_OK);
    EXPECT_EQ(size, 3);
    const char* slot = nullptr;
    ASSERT_EQ(epc_law_state_slot_name(law.get(), 0, &slot), EPC_OK);
    EXPECT_STREQ(slot, "max_overlap_m");
    // No law-specific parameters; a missing yield stress is rejected by name.
    EXPECT_EQ(lawref::create_status(EPC_LAW_FEM_TABLE, lawref::steel_on_flat(), {1.0}), EPC_ERR_INVALID_ARGUMENT);
    const lawref::Pair elastic{{70e9, 0.22, 0.0}, true, {0, 0, 0}};
    EXPECT_EQ(lawref::create_status(EPC_LAW_FEM_TABLE, elastic, {}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("material1.yield_stress"), std::string::npos) << epc_last_error();
}

TEST(FemTableAgainstFem, ReproducesTheFitCasesItIsBuiltFrom) {
    for (const char* file : {"r1000_nu30.csv", "r500_nu30.csv", "r500_nu40.csv", "r2000_nu20.csv", "r100_nu30.csv",
                             "r50_nu30.csv"}) {
        const Errors e = compare(file, "fit");
        EXPECT_LE(e.loading_rms, 0.01) << file;
        EXPECT_LE(e.loading_max, 0.025) << file;
        EXPECT_LE(e.residual, 0.02) << file;
        EXPECT_LE(e.unloading_shape, 0.015) << file;
        EXPECT_LE(e.reloading_shape, 0.015) << file;
        EXPECT_GE(e.residuals, 2) << file;
    }
}

// The limits of a held-out case (not in the table): the same for both cases.
static void expect_held_out_case_within_limits(const char* file) {
    const Errors e = compare(file, "holdout");
    EXPECT_LE(e.loading_rms, 0.012);
    EXPECT_LE(e.loading_max, 0.035);
    EXPECT_LE(e.residual, 0.02);
    EXPECT_LE(e.unloading_shape, 0.02);
    EXPECT_LE(e.reloading_shape, 0.02);
    EXPECT_LE(e.unloading, 0.035);
    EXPECT_LE(e.reloading, 0.035);
    EXPECT_GE(e.residuals, 3);
}

TEST(FemTableAgainstFem, HeldOutCaseE200Nu030) { expect_held_out_case_within_limits("r200_nu30.csv"); }

TEST(FemTableAgainstFem, HeldOutCaseE300Nu025) { expect_held_out_case_within_limits("r300_nu25.csv"); }

TEST(FemTable, IsHertzBelowYieldAndC1There) {
    for (const lawref::Pair& pair : {lawref::steel_on_flat(), lawref::identical({70e9, 0.33, 0.3e9})}) {
        auto law = lawref::make_law(EPC_LAW_FEM_TABLE, pair);
        const double R = 5e-3, dy = lawref::scales(law.get(), R).yield_overlap;
        const double Es = lawref::effective_modulus(pair);
        EXPECT_NEAR(dy, lawref::yield_overlap(Es, lawref::yield_pressure(pair), R), 1e-12 * dy);
        for (double x : {0.01, 0.1, 0.5, 0.9, 1.0}) {
            const lawref::Sample s = lawref::virgin(law.get(), R, x * dy);
            const double hertz = lawref::hertz_force(Es, R, x * dy);
            EXPECT_NEAR(s.force, hertz, 1e-12 * hertz) << x;
            EXPECT_NEAR(s.stiffness, 2 * Es * std::sqrt(R * x * dy), 1e-12 * s.stiffness) << x;
            EXPECT_EQ(s.branch, EPC_BRANCH_ELASTIC);
        }
        // Unloading from an elastic maximum retraces Hertz (no residual overlap).
        auto c = lawref::make_contact(law.get(), R);
        lawref::force_at(c.get(), 0.95 * dy);
        const double back = lawref::force_at(c.get(), 0.4 * dy);
        EXPECT_NEAR(back, lawref::hertz_force(Es, R, 0.4 * dy), 1e-12 * back);
        // Force and slope continuous at yield.
        const lawref::Sample below = lawref::virgin(law.get(), R, dy), above = lawref::virgin(law.get(), R, dy * (1 + 1e-9));
        EXPECT_EQ(above.branch, EPC_BRANCH_PLASTIC);
        EXPECT_LE(lawref::relative_jump(below.force, above.force), 2e-9);
        EXPECT_NEAR(above.stiffness / below.stiffness, 1.0, 1e-8);
    }
}

TEST(FemTable, LoadingIsMonotoneAndSmoothFarBeyondTheTable) {
    // Through the table and its tangent extrapolation (x > 100), at materials inside and outside the FEM grid.
    for (const lawref::Body& b : {lawref::Body{210e9, 0.3, 1e9}, lawref::Body{100e9, 0.25, 1e6},
                                  lawref::Body{100e9, 0.45, 10e9}, lawref::Body{70e9, 0.0, 0.5e9}}) {
        auto law = lawref::make_law(EPC_LAW_FEM_TABLE, lawref::Pair{b, true, {0, 0, 0}});
        const double R = 1e-3, dy = lawref::scales(law.get(), R).yield_overlap;
        const double top = std::min(0.9 * R, 1e4 * dy);
        double previous = 0, previous_stiffness = 0;
        for (int i = 0; i <= 3000; ++i) {
            const double d = 0.01 * dy * std::pow(top / (0.01 * dy), i / 3000.0);
            const lawref::Sample s = lawref::virgin(law.get(), R, d);
            ASSERT_TRUE(std::isfinite(s.force) && std::isfinite(s.stiffness) && s.stiffness > 0) << d / dy;
            EXPECT_GT(s.force, previous) << d / dy;
            if (i > 0) {  // no jumps in the stiffness either (C¹): neighbouring samples 0.5 % apart
                EXPECT_LE(std::fabs(s.stiffness / previous_stiffness - 1), 0.02) << d / dy;
            }
            previous = s.force;
            previous_stiffness = s.stiffness;
        }
    }
}

TEST(FemTable, UnloadingStartsAtTheMaximumEndsAtTheResidualAndReloadingRejoins) {
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, lawref::steel_on_flat());
    const double R = 5e-3, dy = lawref::scales(law.get(), R).yield_overlap;
    for (double xm : {1.0001, 1.5, 5.0, 20.0, 73.0, 100.0, 150.0, 2000.0}) {
        const double dm = xm * dy;
        auto c = lawref::make_contact(law.get(), R);
        const double fm = lawref::force_at(c.get(), dm);
        // Continuity at δ_max, in both directions.
        const lawref::Sample down = lawref::update(c.get(), std::nextafter(dm, 0.0));
        EXPECT_LE(lawref::relative_jump(down.force, fm), 1e-9) << xm;
        EXPECT_EQ(down.branch, EPC_BRANCH_UNLOADING) << xm;
        // The residual overlap: the force vanishes there and not above it.
        const double res = dm - lawref::get_state(law.get(), c.get())[2];
        EXPECT_GT(res, 0.0) << xm;
        EXPECT_LT(res, dm) << xm;
        EXPECT_GT(lawref::force_at(c.get(), res * (1 + 1e-9) + 1e-3 * (dm - res)), 0.0) << xm;
        EXPECT_LE(lawref::force_at(c.get(), res), 1e-12 * fm) << xm;  // δ_res = δ_m − u_m, rounded
        EXPECT_EQ(lawref::force_at(c.get(), 0.5 * res), 0.0) << xm;
        // Re-loading through δ_max onto the virgin curve, continuously.
        const double just_below = lawref::force_at(c.get(), std::nextafter(dm, 0.0));
        const lawref::Sample at = lawref::update(c.get(), dm);
        EXPECT_LE(lawref::relative_jump(just_below, at.force), 1e-9) << xm;
        const lawref::Sample beyond = lawref::update(c.get(), 1.1 * dm);
        EXPECT_EQ(beyond.force, lawref::virgin(law.get(), R, 1.1 * dm).force) << xm;
    }
}

TEST(FemTable, ResidualOverlapGrowsWithTheMaximumAndStaysBelowIt) {
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, lawref::steel_on_flat());
    const double R = 5e-3, dy = lawref::scales(law.get(), R).yield_overlap;
    double previous = 0;
    for (int i = 1; i <= 200; ++i) {
        const double xm = std::pow(1e4, i / 200.0);
        if (xm * dy > 0.9 * R) break;
        auto c = lawref::make_contact(law.get(), R);
        lawref::force_at(c.get(), xm * dy);
        lawref::force_at(c.get(), 0.999 * xm * dy);
        const double ratio = 1 - lawref::get_state(law.get(), c.get())[2] / (xm * dy);
        EXPECT_GE(ratio, previous) << xm;
        EXPECT_LT(ratio, 1.0) << xm;
        previous = ratio;
    }
    EXPECT_GT(previous, 0.7);
}

TEST(FemTable, LoadUnloadReloadCyclesCreateNoEnergy) {
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, lawref::steel_on_flat());
    const double R = 5e-3, dy = lawref::scales(law.get(), R).yield_overlap;
    // Turning points in δ_y: nested partial cycles, separation, cycles across the table edge (100 δ_y).
    const std::vector<double> path = {0, 3, 1, 3.5, 0, 30, 20, 30, 25, 60, 0, 90, 110, 80, 130, 0, 400, 300, 400, 0};
    auto c = lawref::make_contact(law.get(), R);
    double work = 0, loading = 0, f_prev = 0;
    for (size_t k = 1; k < path.size(); ++k) {
        const int n = 2000;
        for (int i = 1; i <= n; ++i) {
            const double d0 = dy * (path[k - 1] + (path[k] - path[k - 1]) * (i - 1) / n);
            const double d1 = dy * (path[k - 1] + (path[k] - path[k - 1]) * double(i) / n);
            const double f = lawref::force_at(c.get(), d1);
            ASSERT_TRUE(std::isfinite(f) && f >= 0.0);
            const double dw = 0.5 * (f + f_prev) * (d1 - d0);
            work += dw;
            if (dw > 0) loading += dw;
            f_prev = f;
        }
        if (path[k] == 0) {
            EXPECT_GE(work, -1e-6 * loading) << "closed at leg " << k;  // dissipated, not created
        }
    }
    EXPECT_GT(work, 0.1 * loading);  // an elastic–plastic law dissipates a good share
}

TEST(FemTable, BadStatesAreRejectedAndLeaveTheContactUntouched) {
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, lawref::steel_on_flat());
    const double R = 5e-3, dy = lawref::scales(law.get(), R).yield_overlap;
    auto c = lawref::make_contact(law.get(), R);
    lawref::force_at(c.get(), 10 * dy);
    lawref::force_at(c.get(), 8 * dy);
    const std::vector<double> before = lawref::get_state(law.get(), c.get());
    ASSERT_GT(before[2], 0.0);
    for (const std::vector<double>& bad : {std::vector<double>{dy, 1.0, 2 * dy},     // recovery > maximum
                                           std::vector<double>{0.0, 1.0, 0.0},       // a force without overlap
                                           std::vector<double>{dy, NAN, 0.0}, std::vector<double>{dy, 1.0, -1e-12}}) {
        EXPECT_EQ(epc_contact_set_state(c.get(), bad.data(), 3), EPC_ERR_INVALID_STATE);
        EXPECT_NE(std::string(epc_last_error()).find("elastic_recovery_m_or_0"), std::string::npos) << epc_last_error();
        EXPECT_EQ(lawref::get_state(law.get(), c.get()), before);
    }
}
