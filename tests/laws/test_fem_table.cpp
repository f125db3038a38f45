// fem_table (law id 9) against the FEM it interpolates and against FEM it has never seen, through the public C
// header only. References are independent of the law's code: the raw CalculiX CSVs of core/calibration/fem_data
// and core/calibration/fem_hemisphere (read here), Hertz's closed form, and the invariants (continuity, monotone
// loading, energy). Parts (1)–(2) are table 1 (calibration 1, the 0.1.0 table, from fem_data); table 2 (calibration
// 2, the default, from fem_hemisphere) has its own section at the end: every grid case and every held-out case of
// that folder, with the limits measured there.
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
//  (3) Table 1 Hertz exactly below yield; both tables C¹ at yield, continuous at δ_max, unloading never above the
//      virgin curve, monotone loading, no energy created over cycles, also for materials outside the tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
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

using epc_test::fem_residual_overlap;

struct Errors {
    double loading_max = 0, loading_rms = 0, unloading = 0, unloading_shape = 0, reloading = 0, reloading_shape = 0,
           residual = 0;
    double loading_max_beyond = 0, unloading_beyond = 0;  // table 2: virgin points beyond x_top, cycles from there
    double elastic_max = 0;                                // |F/F_FEM − 1| for 0.2 δ_y ≤ δ < δ_y
    int residuals = 0;
};

// Drives the law (the given calibration) along the FEM's own overlap path and compares every point. Virgin points
// beyond x_top δ_y, and the unloading and re-loading from a maximum beyond it, count in the *_beyond measures only.
Errors compare(const std::string& file, const std::string& role, int calibration = 1, double x_top = HUGE_VAL) {
    const FemCase fem = read_case(file);
    EXPECT_EQ(fem.header.at("role"), role) << file;
    const double E = fem.number("E_Pa"), nu = fem.number("nu"), sy = fem.number("sigma_y_Pa"), R = fem.number("R_m");
    lawref::Pair flat{{E, nu, sy}, true, {0, 0, 0}};
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, flat, {static_cast<double>(calibration)});
    auto contact = lawref::make_contact(law.get(), R);
    const double dy = lawref::scales(law.get(), R).yield_overlap;
    EXPECT_NEAR(dy, fem.number("delta_y_m"), 1e-9 * dy);  // the FEM and the law agree on Eq. 2

    Errors e;
    double cycle_max = 0, law_max = 0, sum2 = 0, overlap_max = 0;
    int n_loading = 0;
    std::map<int, std::vector<FemPoint>> unloading_of_cycle;
    std::map<int, double> law_residual_of_cycle;
    double previous_law_force = 0, previous_overlap = 0;
    for (const FemPoint& p : fem.points) {
        std::vector<double> state_before = lawref::get_state(law.get(), contact.get());
        double force = 0;
        EXPECT_EQ(epc_contact_update(contact.get(), p.overlap, &force, nullptr, nullptr), EPC_OK) << epc_last_error();
        const bool beyond = overlap_max > x_top * dy * (1 + 1e-9);
        if (p.phase == "loading") {
            if (p.overlap >= dy && p.force > 0 && p.overlap > x_top * dy * (1 + 1e-9)) {
                e.loading_max_beyond = std::max(e.loading_max_beyond, std::fabs(force / p.force - 1));
            } else if (p.overlap >= dy && p.force > 0) {
                const double rel = std::fabs(force / p.force - 1);
                e.loading_max = std::max(e.loading_max, rel);
                sum2 += rel * rel;
                ++n_loading;
            } else if (p.overlap >= 0.2 * dy && p.force > 0) {
                e.elastic_max = std::max(e.elastic_max, std::fabs(force / p.force - 1));
            }
            cycle_max = std::max(cycle_max, p.force);
            law_max = std::max(law_max, force);
            overlap_max = std::max(overlap_max, p.overlap);
        } else if (beyond && (p.phase == "unloading" || p.phase == "reloading")) {
            e.unloading_beyond = std::max(e.unloading_beyond, std::fabs(force - p.force) / cycle_max);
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
        if (unloading.front().overlap > x_top * dy) continue;  // from a maximum beyond the table: *_beyond
        EXPECT_TRUE(law_residual_of_cycle.count(cycle)) << file << " cycle " << cycle;
        if (!law_residual_of_cycle.count(cycle)) continue;
        e.residual = std::max(e.residual, std::fabs(law_residual_of_cycle[cycle] / fem_residual - 1));
        ++e.residuals;
    }
    std::printf("fem_table (calibration %d) vs %s (%s): loading max %.2f%% rms %.2f%%; residual overlap max %.2f%% "
                "(%d unloadings); unloading shape %.2f%% / absolute %.2f%% of F_max; re-loading shape %.2f%% / "
                "absolute %.2f%%; elastic (0.2-1 delta_y) %.2f%%",
                calibration, file.c_str(), role.c_str(), 100 * e.loading_max, 100 * e.loading_rms, 100 * e.residual,
                e.residuals, 100 * e.unloading_shape, 100 * e.unloading, 100 * e.reloading_shape, 100 * e.reloading,
                100 * e.elastic_max);
    if (x_top < HUGE_VAL)
        std::printf("; beyond %g delta_y: loading %.2f%%, unloading/re-loading %.2f%% of F_max", x_top,
                    100 * e.loading_max_beyond, 100 * e.unloading_beyond);
    std::printf("\n");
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
    // One law parameter since table 2: `calibration` 0 (the newest), 1, 2 or 3; anything else is rejected by name.
    for (double ok : {0.0, 1.0, 2.0, 3.0})
        EXPECT_EQ(lawref::create_status(EPC_LAW_FEM_TABLE, lawref::steel_on_flat(), {ok}), EPC_OK) << ok;
    for (double bad : {4.0, -1.0, 1.5, double(NAN)}) {
        EXPECT_EQ(lawref::create_status(EPC_LAW_FEM_TABLE, lawref::steel_on_flat(), {bad}), EPC_ERR_INVALID_ARGUMENT)
            << bad;
        EXPECT_NE(std::string(epc_last_error()).find("parameters[0]"), std::string::npos) << epc_last_error();
        if (!std::isnan(bad)) {
            EXPECT_NE(std::string(epc_last_error()).find("calibration"), std::string::npos) << epc_last_error();
        }
    }
    EXPECT_EQ(lawref::create_status(EPC_LAW_FEM_TABLE, lawref::steel_on_flat(), {1.0, 1.0}), EPC_ERR_INVALID_ARGUMENT);
    // A missing yield stress is rejected by name.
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

TEST(FemTable, Table1IsHertzBelowYieldAndC1There) {
    for (const lawref::Pair& pair : {lawref::steel_on_flat(), lawref::identical({70e9, 0.33, 0.3e9})}) {
        auto law = lawref::make_law(EPC_LAW_FEM_TABLE, pair, {1.0});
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
    for (const double calibration : {1.0, 2.0, 3.0})
    for (const lawref::Body& b : {lawref::Body{210e9, 0.3, 1e9}, lawref::Body{100e9, 0.25, 1e6},
                                  lawref::Body{100e9, 0.45, 10e9}, lawref::Body{70e9, 0.0, 0.5e9},
                                  lawref::Body{200e9, 0.3, 200e9 / 30}, lawref::Body{200e9, 0.3, 200e9 / 3000},
                                  lawref::Body{200e9, 0.49, 40e9}}) {
        SCOPED_TRACE("calibration " + std::to_string(calibration) + ", E/sigma_y " + std::to_string(b.E / b.sy));
        auto law = lawref::make_law(EPC_LAW_FEM_TABLE, lawref::Pair{b, true, {0, 0, 0}}, {calibration});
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
  for (const lawref::Pair& pair : {lawref::steel_on_flat(), lawref::Pair{{200e9, 0.3, 200e9 / 30}, true, {0, 0, 0}},
                                   lawref::identical({70e9, 0.33, 0.3e9})})
  for (const double calibration : {1.0, 2.0, 3.0}) {
    SCOPED_TRACE("calibration " + std::to_string(calibration));
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, pair, {calibration});
    const double R = 5e-3, dy = lawref::scales(law.get(), R).yield_overlap;
    for (double xm : {1.0001, 1.5, 5.0, 20.0, 73.0, 100.0, 150.0, 2000.0}) {
        const double dm = xm * dy;
        if (dm > 0.5 * R) continue;  // a soft material: the overlap stays below R*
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
        // Below δ_max the branch never rises above the virgin curve (re-loading rejoins it from below).
        auto d = lawref::make_contact(law.get(), R);
        lawref::force_at(d.get(), dm);
        for (int i = 1; i < 200; ++i) {
            const double delta = dm * i / 200.0;
            const double f = lawref::force_at(d.get(), delta);
            EXPECT_LE(f, lawref::virgin(law.get(), R, delta).force) << xm << " at " << i;
        }
    }
  }
}

TEST(FemTable, ResidualOverlapGrowsWithTheMaximumAndStaysBelowIt) {
  for (const double calibration : {1.0, 2.0, 3.0}) {
    SCOPED_TRACE("calibration " + std::to_string(calibration));
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, lawref::steel_on_flat(), {calibration});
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
}

TEST(FemTable, LoadUnloadReloadCyclesCreateNoEnergy) {
  // Inside and outside the tables' materials (E/sigma_y 10 and 1e5, nu 0.49) and far beyond their overlaps.
  for (const lawref::Pair& pair : {lawref::steel_on_flat(), lawref::Pair{{200e9, 0.3, 200e9 / 30}, true, {0, 0, 0}},
                                   lawref::Pair{{200e9, 0.3, 200e9 / 10}, true, {0, 0, 0}},
                                   lawref::Pair{{200e9, 0.49, 200e9 / 1e5}, true, {0, 0, 0}},
                                   lawref::identical({70e9, 0.33, 0.3e9})})
  for (const double calibration : {1.0, 2.0, 3.0}) {
    SCOPED_TRACE("calibration " + std::to_string(calibration) + ", E/sigma_y " +
                 std::to_string(pair.b1.E / pair.b1.sy));
    auto law = lawref::make_law(EPC_LAW_FEM_TABLE, pair, {calibration});
    const double R = 5e-3, dy = lawref::scales(law.get(), R).yield_overlap;
    // Turning points in δ_y: nested partial cycles, separation, cycles across the table edge (100 δ_y).
    std::vector<double> path = {0, 3, 1, 3.5, 0, 30, 20, 30, 25, 60, 0, 90, 110, 80, 130, 0, 400, 300, 400, 0};
    for (double& x : path) x *= std::min(1.0, 0.5 * R / (400 * dy));  // a very soft sphere: up to δ = R/2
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

// ---------------------------------------------------------------------------------------------------- table 2
// Table 2 (calibration 2, the default) against the whole-hemisphere FEM (core/calibration/fem_hemisphere: NLGEOM,
// δ = approach of the centre). Grid cases (role fit, kind cyclic) are in the table; held-out cases (role holdout)
// are not. Every case in the folder is compared, so a case added to the grid and the table regenerated is tested.
namespace {

const char* const hemisphere = "../fem_hemisphere/";  // relative to EPC_FEM_DATA_DIR (core/calibration/fem_data)
constexpr double table2_top = 200.0;                   // the table's last loading knot, in δ_y

std::vector<std::string> hemisphere_cases(const std::string& role) {
    std::vector<std::string> out;
    const std::filesystem::path dir = std::filesystem::path(EPC_FEM_DATA_DIR) / hemisphere;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (entry.path().extension() != ".csv" || name[0] != 'r') continue;
        std::ifstream in(entry.path());
        std::string line, got_role, kind;
        while (std::getline(in, line) && line.rfind("# ", 0) == 0) {
            if (line.rfind("# role: ", 0) == 0) got_role = line.substr(8);
            if (line.rfind("# kind: ", 0) == 0) kind = line.substr(8);
        }
        if (got_role == role && kind == "cyclic") out.push_back(name);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

// The cases a generated table was built from: its header's "Inputs (...): a, b, c." line (make_fem_table.py writes
// it), as CSV names. A fit case that arrived after the table was generated is not among them.
static std::vector<std::string> table_inputs(const char* header) {
    std::ifstream in(std::string(EPC_CORE_INCLUDE_DIR) + "/epcontact/core/calibration/" + header);
    std::string line;
    std::vector<std::string> out;
    while (std::getline(in, line)) {
        if (line.rfind("// Inputs", 0) != 0) continue;
        std::stringstream names(line.substr(line.find("): ") + 3));
        std::string name;
        while (std::getline(names, name, ',')) {
            name.erase(0, name.find_first_not_of(' '));
            if (!name.empty() && name.back() == '.') name.pop_back();
            out.push_back(name + ".csv");
        }
    }
    return out;
}

// The bounds every grid case of a finite-strain table meets (loading_max: the raw FEM's sawtooth decides it).
void expect_grid_case_reproduced(const std::string& name, int table, double loading_max) {
    const Errors e = compare(hemisphere + name, "fit", table, table2_top);
    EXPECT_LE(e.loading_rms, 0.006) << name;
    EXPECT_LE(e.loading_max, loading_max) << name;
    EXPECT_LE(e.elastic_max, 0.006) << name;
    EXPECT_LE(e.residual, 0.015) << name;
    EXPECT_LE(e.unloading_shape, 0.02) << name;
    EXPECT_LE(e.unloading, 0.025) << name;
    EXPECT_LE(e.reloading_shape, 0.02) << name;
    EXPECT_LE(e.reloading, 0.025) << name;
    EXPECT_GE(e.residuals, 3) << name;
}

// Measured limits of a table on the held-out cases (a case without its own limits takes r150_nu35's).
struct HeldOutLimits {
    double loading_max, loading_rms, residual, unloading, reloading;
};
void expect_held_out_within(int table, const std::map<std::string, HeldOutLimits>& limits) {
    const std::vector<std::string> cases = hemisphere_cases("holdout");
    ASSERT_GE(cases.size(), 3u);
    for (const std::string& name : cases) {
        const Errors e = compare(hemisphere + name, "holdout", table, table2_top);
        const HeldOutLimits l = limits.count(name) ? limits.at(name) : limits.at("r150_nu35.csv");
        EXPECT_LE(e.loading_max, l.loading_max) << name;
        EXPECT_LE(e.loading_rms, l.loading_rms) << name;
        EXPECT_LE(e.elastic_max, 0.006) << name;
        EXPECT_LE(e.residual, l.residual) << name;
        EXPECT_LE(e.unloading, l.unloading) << name;
        EXPECT_LE(e.reloading, l.reloading) << name;
        EXPECT_GE(e.residuals, 2) << name;
    }
}

TEST(FemTable2AgainstFem, ReproducesTheGridCasesItIsBuiltFrom) {
    // The table holds the sawtooth-free trend of each case (the raw force carries an element-crossing sawtooth,
    // single points to ~2 %), the FEM residual overlaps and unloading shapes at the knots x_m = 1, 2, 5, 10, 20, 50,
    // 100, 150, 200; between knots the residual and shape are interpolated in ln x_m.
    const std::vector<std::string> fit = hemisphere_cases("fit"), inputs = table_inputs("fem_table_data_2.hpp");
    std::vector<std::string> cases;
    for (const std::string& name : inputs) {
        EXPECT_NE(std::find(fit.begin(), fit.end(), name), fit.end()) << name << ": an input of table 2 without its CSV";
        cases.push_back(name);
    }
    ASSERT_GE(cases.size(), 7u);
    for (const std::string& name : cases) expect_grid_case_reproduced(name, 2, 0.025);
}

TEST(FemTable2AgainstFem, HeldOutCases) {
    // Measured limits (the target is 2 % of F_max; see core/calibration/README.md for what misses it and why):
    // r150_nu35 lies between grid rows that have data up to its 200 δ_y; r60_nu22 leans on the E/σ_y = 30 row,
    // whose FEM stops at δ/R = 0.1 (17 δ_y), so at 20–70 δ_y it is the table's continuation of that row.
    expect_held_out_within(2, {
        {"r150_nu35.csv", {0.037, 0.007, 0.01, 0.035, 0.035}},  // measured 3.51, 0.66, 0.88, 3.37, 3.36 %
        {"r60_nu22.csv", {0.055, 0.012, 0.04, 0.10, 0.04}},     // measured 5.12, 1.04, 3.46, 9.42, 3.55 %
        {"r500_nu30.csv", {0.022, 0.006, 0.006, 0.012, 0.007}}, // measured 2.00, 0.46, 0.40, 0.88, 0.42 %
    });
}

TEST(FemTable2AgainstFem, BeyondTheTableTheErrorIsReportedNotHidden) {
    // r150_nu35 goes on to 422 δ_y (δ/R = 0.1), beyond every grid case's data (the grid stops at 150–200 δ_y):
    // there the law is the tangent of the table, stiffer than the FEM. Bounded here as measured, so that a change
    // that makes it worse is seen.
    const Errors e = compare(std::string(hemisphere) + "r150_nu35.csv", "holdout", 2, table2_top);
    EXPECT_GT(e.loading_max_beyond, 0.0);
    EXPECT_LE(e.loading_max_beyond, 0.22);  // measured 17.8 %
    EXPECT_LE(e.unloading_beyond, 0.27);    // measured 23.2 % of F_max
}

// ---------------------------------------------------------------------------------------------------- table 3
// Table 3 (calibration 3, the default): table 2's method on every grid case of the folder (make_fem_table.py
// --number 3 takes whichever exist), the same held-out cases.
TEST(FemTable3AgainstFem, ReproducesEveryGridCase) {
    const std::vector<std::string> fit = hemisphere_cases("fit"), inputs = table_inputs("fem_table_data_3.hpp");
    for (const std::string& name : fit)
        EXPECT_NE(std::find(inputs.begin(), inputs.end(), name), inputs.end())
            << name << ": a grid case that is not in table 3 (run make_fem_table.py --number 3)";
    ASSERT_GE(inputs.size(), 14u);
    // loading: measured 2.58 % (r300_nu15, the sawtooth), else <= 2.31 %
    for (const std::string& name : inputs) expect_grid_case_reproduced(name, 3, 0.027);
}

TEST(FemTable3AgainstFem, HeldOutCases) {
    // Measured limits. Against table 2 the ν = 0.15 column now has FEM at E/σ_y 300 and 1000 where table 2 filled
    // it from the ν-effect of other rows, and E/σ_y 1000 is a row: r60_nu22 and r150_nu35 (ν between 0.15 and 0.3,
    // 0.3 and 0.45) come closer (loading 5.12 -> 3.21 %, 3.51 -> 2.76 %; r60's unloading 9.42 -> 5.33 % of F_max).
    expect_held_out_within(3, {
        {"r150_nu35.csv", {0.029, 0.007, 0.01, 0.035, 0.035}},  // measured 2.76, 0.60, 0.88, 3.36, 3.36 %
        {"r60_nu22.csv", {0.034, 0.008, 0.02, 0.056, 0.01}},    // measured 3.21, 0.73, 1.76, 5.33, 0.85 %
        {"r500_nu30.csv", {0.022, 0.005, 0.006, 0.008, 0.004}}, // measured 2.03, 0.45, 0.48, 0.67, 0.26 %
    });
    // Beyond every grid case's data (r150_nu35 to 422 δ_y) the table's tangent, as for table 2.
    const Errors beyond = compare(std::string(hemisphere) + "r150_nu35.csv", "holdout", 3, table2_top);
    EXPECT_LE(beyond.loading_max_beyond, 0.12);  // measured 11.2 %
    EXPECT_LE(beyond.unloading_beyond, 0.22);    // measured 20.4 % of F_max
}

TEST(FemTable3, CalibrationZeroIsTheNewestAndTwoAndOneKeepTheirTables) {
    const lawref::Pair pair = lawref::identical({70e9, 0.33, 0.3e9});
    auto newest = lawref::make_law(EPC_LAW_FEM_TABLE, pair), zero = lawref::make_law(EPC_LAW_FEM_TABLE, pair, {0.0}),
         three = lawref::make_law(EPC_LAW_FEM_TABLE, pair, {3.0}), two = lawref::make_law(EPC_LAW_FEM_TABLE, pair, {2.0}),
         one = lawref::make_law(EPC_LAW_FEM_TABLE, pair, {1.0});
    const double R = 2.5e-3, dy = lawref::scales(three.get(), R).yield_overlap;
    auto c0 = lawref::make_contact(newest.get(), R), cz = lawref::make_contact(zero.get(), R),
         c3 = lawref::make_contact(three.get(), R), c2 = lawref::make_contact(two.get(), R),
         c1 = lawref::make_contact(one.get(), R);
    double from_table1 = 0, from_table2 = 0;
    for (double x : {0.5, 3.0, 20.0, 12.0, 25.0, 60.0, 10.0, 0.0, 80.0}) {
        const double f3 = lawref::force_at(c3.get(), x * dy);
        EXPECT_EQ(lawref::force_at(c0.get(), x * dy), f3) << x;
        EXPECT_EQ(lawref::force_at(cz.get(), x * dy), f3) << x;
        const double f1 = lawref::force_at(c1.get(), x * dy), f2 = lawref::force_at(c2.get(), x * dy);
        if (f3 > 0) {
            from_table1 = std::max(from_table1, std::fabs(f1 / f3 - 1));
            from_table2 = std::max(from_table2, std::fabs(f2 / f3 - 1));
        }
    }
    EXPECT_GT(from_table1, 0.005);  // two different FEM data sets
    EXPECT_GT(from_table2, 0.0);    // the same FEM, more grid cases: E/σ_y 300 at ν 0.33 blends new cells
}

TEST(FemTable2, FiniteSphereTermIsC1AtYieldAndVanishesForHardMaterials) {
    for (const double e_over_sy : {30.0, 60.0, 300.0, 1e4}) {
        auto law = lawref::make_law(EPC_LAW_FEM_TABLE, lawref::Pair{{200e9, 0.3, 200e9 / e_over_sy}, true, {0, 0, 0}});
        const double R = 1e-3, dy = lawref::scales(law.get(), R).yield_overlap;
        const lawref::Sample below = lawref::virgin(law.get(), R, dy), above = lawref::virgin(law.get(), R, dy * (1 + 1e-9));
        EXPECT_EQ(below.branch, EPC_BRANCH_ELASTIC);
        EXPECT_EQ(above.branch, EPC_BRANCH_PLASTIC);
        EXPECT_LE(lawref::relative_jump(below.force, above.force), 2e-9) << e_over_sy;
        EXPECT_NEAR(above.stiffness / below.stiffness, 1.0, 1e-8) << e_over_sy;
        // Below yield F/F_Hertz − 1 = κ a/R (the FEM's finite-sphere stiffening, core/calibration/README.md): at
        // least 0 and, on a flat, at most 0.5 a/R (κ ≤ 0.45 in the table, a/R = sqrt(δ/R)).
        const double Es = lawref::effective_modulus(lawref::Pair{{200e9, 0.3, 200e9 / e_over_sy}, true, {0, 0, 0}});
        for (double x : {0.1, 0.5, 1.0}) {
            const double ratio = lawref::virgin(law.get(), R, x * dy).force / lawref::hertz_force(Es, R, x * dy) - 1;
            EXPECT_GE(ratio, 0.0) << e_over_sy << " " << x;
            EXPECT_LE(ratio, 0.5 * std::sqrt(x * dy / R)) << e_over_sy << " " << x;
        }
    }
}
