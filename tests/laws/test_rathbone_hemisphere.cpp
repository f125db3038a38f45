// The rathbone law's default constants (calibration 2) against the whole-hemisphere FEM reference
// (core/calibration/fem_hemisphere: CalculiX, finite strain, δ = approach of the centre), driven along the FEM's own
// overlap path through the handle, on rigid flats:
//   * the HELD-OUT cases (r60_nu22, r150_nu35): no fit and no choice of form looked at them;
//   * the grid cases the constants were fitted to (a regression guard on the fit, looser where the fit is worse);
// two identical deformable spheres (core/calibration/fem_pairs) against the sphere on a flat of their material;
// and what the law does beyond the data (overlaps up to R*, materials outside the calibrated box): finite forces,
// a rising virgin curve, no energy created over load–unload–reload cycles. Calibration 1 (the constants of 0.1.0)
// is held bit-exact by tests/checkpoint and against the old FEM by test_rathbone.cpp.
//
// Measures (core/calibration/README.md, "Calibration set 2"): loading, max |F/F_FEM − 1| over the virgin points
// with δ ≥ δ_y, against the raw FEM points and against their sawtooth-free trend (least-squares polynomial of
// degree 6 of ln(F/x^{3/2}) in ln x, x = δ/δ_y, over x ≥ 1: the element-crossing sawtooth of the FEM is far
// shorter than anything it can follow); residual overlap, |δ_res/δ_res,FEM − 1| per full unloading, δ_res,FEM
// where the last two loaded FEM points extrapolate to F = 0; unloading and re-loading, max |F − F_FEM|/F_max,FEM
// along each branch (this carries the loading error at δ_max and the residual-overlap error with it).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "fem_csv.hpp"
#include "epcontact/core/calibration/rathbone_calibration_2.hpp"
#include "epcontact/core/calibration/rathbone_pair_rule.hpp"
#include "law_reference.hpp"

#ifndef EPC_FEM_HEMISPHERE_DIR
#error "EPC_FEM_HEMISPHERE_DIR must name core/calibration/fem_hemisphere"
#endif
#ifndef EPC_FEM_PAIRS_DIR
#error "EPC_FEM_PAIRS_DIR must name core/calibration/fem_pairs"
#endif

namespace {

using epc_test::FemCase;
using epc_test::FemPoint;

// Least-squares polynomial of degree 6 through (z, y), z scaled to [−1, 1]; returns the fitted values.
std::vector<double> polynomial_trend(const std::vector<double>& z_in, const std::vector<double>& y) {
    constexpr int n = 7;
    const double lo = *std::min_element(z_in.begin(), z_in.end()), hi = *std::max_element(z_in.begin(), z_in.end());
    std::vector<double> z(z_in.size());
    for (size_t i = 0; i < z.size(); ++i) z[i] = (2 * z_in[i] - lo - hi) / (hi - lo);
    long double a[n][n + 1] = {};
    for (size_t i = 0; i < z.size(); ++i) {
        long double pw[n];
        pw[0] = 1;
        for (int k = 1; k < n; ++k) pw[k] = pw[k - 1] * z[i];
        for (int r = 0; r < n; ++r) {
            for (int c = 0; c < n; ++c) a[r][c] += pw[r] * pw[c];
            a[r][n] += pw[r] * y[i];
        }
    }
    for (int c = 0; c < n; ++c) {  // Gauss–Jordan with partial pivoting
        int best = c;
        for (int r = c + 1; r < n; ++r)
            if (std::fabs(static_cast<double>(a[r][c])) > std::fabs(static_cast<double>(a[best][c]))) best = r;
        for (int k = 0; k <= n; ++k) std::swap(a[c][k], a[best][k]);
        for (int r = 0; r < n; ++r) {
            if (r == c) continue;
            const long double f = a[r][c] / a[c][c];
            for (int k = c; k <= n; ++k) a[r][k] -= f * a[c][k];
        }
    }
    std::vector<double> out(z.size());
    for (size_t i = 0; i < z.size(); ++i) {
        long double v = 0, pw = 1;
        for (int k = 0; k < n; ++k, pw *= z[i]) v += a[k][n] / a[k][k] * pw;
        out[i] = static_cast<double>(v);
    }
    return out;
}

using epc_test::fem_residual_overlap;

struct Errors {
    double loading_raw = 0, loading_trend = 0, residual = 0, unloading = 0, reloading = 0;
    int full_unloadings = 0;
};

// The pair and radius a DEM code would give the law for a FEM case: one sphere on a rigid flat (fem_hemisphere), or
// the two spheres' materials and the pair's R* (fem_pairs, kind "pair"; an elastic sphere gets σ_y = E, so that the
// other yields first).
std::pair<lawref::Pair, double> case_pair(const FemCase& fem) {
    if (fem.header.count("kind") && fem.header.at("kind") == "pair") {
        auto body = [&](const std::string& s) {
            const double E = fem.number("E" + s + "_Pa");
            const std::string sy = fem.header.at("sigma_y" + s + "_Pa");
            return lawref::Body{E, fem.number("nu" + s), sy == "elastic" ? E : std::stod(sy)};
        };
        return {lawref::Pair{body("1"), false, body("2")}, fem.number("R_star_m")};
    }
    return {lawref::Pair{{fem.number("E_Pa"), fem.number("nu"), fem.number("sigma_y_Pa")}, true, {0, 0, 0}},
            fem.number("R_m")};
}

Errors run_case(const std::string& file, const char* role, std::vector<double> parameters = {},
                const std::string& folder = EPC_FEM_HEMISPHERE_DIR) {
    Errors e;
    const FemCase fem = epc_test::read_fem_case(folder, file);
    EXPECT_EQ(fem.header.at("role"), role) << file;
    EXPECT_EQ(fem.header.at("strain_theory").rfind("NLGEOM", 0), 0u) << file;
    const auto [pair, R] = case_pair(fem);
    // a pair of spheres: the radius ratio R1/R2 of its FEM, the default calibration and pair rule
    if (parameters.empty() && fem.header.count("kind") && fem.header.at("kind") == "pair")
        parameters = {0.0, fem.number("R1_m") / fem.number("R2_m")};
    auto law = lawref::make_law(EPC_LAW_RATHBONE, pair, parameters);
    auto contact = lawref::make_contact(law.get(), R);
    const double dy = lawref::scales(law.get(), R).yield_overlap;
    EXPECT_NEAR(dy, fem.number("delta_y_m"), 1e-9 * dy) << "the FEM and the law agree on Eq. 2";

    std::vector<double> virgin_x, virgin_fem, virgin_law;
    std::vector<FemPoint> unloading;  // FEM points of the current unloading
    double fem_max = 0, law_residual = NAN;
    std::string previous_phase = "loading";
    auto close_unloading = [&] {
        const double dres = fem_residual_overlap(unloading);
        if (!std::isnan(dres)) {
            e.residual = std::max(e.residual, std::fabs(law_residual / dres - 1));
            ++e.full_unloadings;
        }
        unloading.clear();
    };
    for (const FemPoint& p : fem.points) {
        const lawref::Sample s = lawref::update(contact.get(), p.overlap);
        EXPECT_TRUE(std::isfinite(s.force) && s.force >= 0) << file << " at " << p.overlap;
        if (p.phase == "unloading" && previous_phase != "unloading") {
            const std::vector<double> state = lawref::get_state(law.get(), contact.get());
            law_residual = state[2] > 0 ? state[0] : NAN;  // unloading mode: slot 0 is δ_res (docs/state.md)
        }
        if (p.phase != "unloading" && previous_phase == "unloading") close_unloading();
        if (p.phase == "loading") {
            fem_max = std::max(fem_max, p.force);
            if (p.overlap >= dy && p.force > 0 && (virgin_x.empty() || p.overlap / dy > virgin_x.back())) {
                virgin_x.push_back(p.overlap / dy);
                virgin_fem.push_back(p.force);
                virgin_law.push_back(s.force);
            }
        } else if (p.phase == "unloading") {
            e.unloading = std::max(e.unloading, std::fabs(s.force - p.force) / fem_max);
            unloading.push_back(p);
        } else if (p.phase == "reloading") {
            e.reloading = std::max(e.reloading, std::fabs(s.force - p.force) / fem_max);
        }
        previous_phase = p.phase;
    }
    if (previous_phase == "unloading") close_unloading();
    std::vector<double> lx, ly;
    for (size_t i = 0; i < virgin_x.size(); ++i) {
        lx.push_back(std::log(virgin_x[i]));
        ly.push_back(std::log(virgin_fem[i]) - 1.5 * lx.back());
        e.loading_raw = std::max(e.loading_raw, std::fabs(virgin_law[i] / virgin_fem[i] - 1));
    }
    const std::vector<double> trend = polynomial_trend(lx, ly);
    for (size_t i = 0; i < virgin_x.size(); ++i)
        e.loading_trend =
            std::max(e.loading_trend, std::fabs(virgin_law[i] / std::exp(trend[i] + 1.5 * lx[i]) - 1));
    std::printf("%s (%s): loading %.2f%% against the trend, %.2f%% raw; residual overlap %.2f%% (%d full "
                "unloadings); unloading %.2f%%, re-loading %.2f%% of F_max\n",
                file.c_str(), role, 100 * e.loading_trend, 100 * e.loading_raw, 100 * e.residual, e.full_unloadings,
                100 * e.unloading, 100 * e.reloading);
    return e;
}

struct Bounds {
    const char* file;
    double loading_trend, loading_raw, residual, unloading, reloading;
};

void check(const Bounds& b, const char* role) {
    const Errors e = run_case(b.file, role);
    EXPECT_GE(e.full_unloadings, 3) << b.file;
    EXPECT_LE(e.loading_trend, b.loading_trend) << b.file;
    EXPECT_LE(e.loading_raw, b.loading_raw) << b.file;
    EXPECT_LE(e.residual, b.residual) << b.file;
    EXPECT_LE(e.unloading, b.unloading) << b.file;
    EXPECT_LE(e.reloading, b.reloading) << b.file;
}

}  // namespace

// The held-out cases. The targets were loading <= 1.5 % against the trend (<= 2 % raw), residual overlap <= 2 %,
// unloading and re-loading <= 1.5 % of F_max (core/calibration/README.md, "Calibration 2"): r60_nu22 meets them but
// for its residual overlap (2.3 %); r150_nu35 misses them; r500_nu30 (computed after the fit, looked at once, with
// these constants) meets them for its residual overlap (0.4 %) and re-loading (0.9 %), not for its loading (1.7 %
// against the trend, 2.5 % raw) and unloading (2.5 %). These bounds are what the evaluation of the final constants
// (fitted to the nine grid cases) gave (form_study.py --final), plus 10 % and 0.2 points, so that a change that makes
// the law worse on data it never saw fails here. r150_nu35 reaches 422 δ_y, twice the grid's largest x: its last
// unloading (beyond the law's hold at 225 δ_y) is off by 34 % of F_max, its loading by 3.2 % there; up to 150 δ_y
// it is within 0.7 % (loading), 0.5 % (residual), 2.2 % (unloading).
TEST(RathboneHemisphereHeldOut, E60Nu022) { check({"r60_nu22.csv", 0.007, 0.020, 0.028, 0.018, 0.018}, "holdout"); }
TEST(RathboneHemisphereHeldOut, E500Nu030) { check({"r500_nu30.csv", 0.0206, 0.0295, 0.0065, 0.0295, 0.0119}, "holdout"); }
TEST(RathboneHemisphereHeldOut, E150Nu035) { check({"r150_nu35.csv", 0.038, 0.052, 0.072, 0.375, 0.027}, "holdout"); }

// The fitted cases: what the fit achieves on its own data (fem_hemisphere/fit_report.md) plus 15 % and 0.2 points;
// a regression guard.
TEST(RathboneHemisphereGrid, FittedCases) {
    const Bounds grid[] = {
        {"r100_nu15.csv", 0.018, 0.033, 0.027, 0.057, 0.056},
        {"r100_nu30.csv", 0.027, 0.042, 0.016, 0.039, 0.039},
        {"r100_nu45.csv", 0.016, 0.028, 0.031, 0.136, 0.012},
        {"r3000_nu30.csv", 0.014, 0.030, 0.012, 0.022, 0.019},
        {"r300_nu30.csv", 0.025, 0.034, 0.008, 0.034, 0.013},
        {"r300_nu45.csv", 0.022, 0.033, 0.014, 0.031, 0.014},
        {"r30_nu15.csv", 0.019, 0.021, 0.039, 0.024, 0.013},
        {"r30_nu30.csv", 0.017, 0.021, 0.020, 0.021, 0.011},
        {"r30_nu45.csv", 0.013, 0.018, 0.019, 0.016, 0.011},
    };
    for (const Bounds& b : grid) check(b, "fit");
}

// Two identical deformable spheres (core/calibration/fem_pairs/same_r1_e300: two hemispheres apex to apex, δ the
// change of the centre distance) are each one sphere on a rigid flat at δ/2; the law, created for the pair with both
// materials and R* = R/2, claims exactly that mapping (rathbone.hpp). So its errors on the pair FEM must be its
// errors on the sphere-on-flat FEM of the same material (r300_nu30), to within the two FEMs' difference (0.1 %,
// fem_pairs/verification.md) and their different sampling (30 and 45 increments per doubling).
TEST(RathbonePairs, IdenticalSpheresHaveTheErrorsOfTheSphereOnAFlat) {
    const Errors pair = run_case("same_r1_e300.csv", "check", {}, EPC_FEM_PAIRS_DIR);
    const Errors flat = run_case("r300_nu30.csv", "fit");
    EXPECT_GE(pair.full_unloadings, 3);
    EXPECT_NEAR(pair.loading_trend, flat.loading_trend, 0.004);
    EXPECT_NEAR(pair.loading_raw, flat.loading_raw, 0.006);
    EXPECT_NEAR(pair.residual, flat.residual, 0.004);
    EXPECT_NEAR(pair.unloading, flat.unloading, 0.004);
    EXPECT_NEAR(pair.reloading, flat.reloading, 0.004);
}

// An elastic sphere 20 times stiffer on a soft elastic-plastic one (E/σ_y = 100), at equal radii and with the soft
// sphere 4 times larger (core/calibration/fem_pairs/hard_on_soft_r1, hard_on_soft_r4: the pair rule's fit cases):
// the soft sphere is indented, not flattened, and carries up to 12 % more force than the sphere-on-flat problem the
// plain mapping gives (R*, E*, the softer body's yield), with up to 26 % more elastic recovery. The rule's two
// constants, fitted to both, bring every branch near the pair targets (3 %; residual 4 %) but not within them: the
// loading error is 3.8 % on both (fit_pair_rule.py), the one-parameter load factor in δ/R* cannot follow both at
// once. Bounds: what the fitted law gives here (printed) plus 10 % and 0.2 points; the plain mapping (pair_rule = 1)
// is far beyond them.
TEST(RathbonePairs, HardOnSoftFitCasesWithThePairRuleAndWithout) {
    struct Case {
        const char* file;
        double loading, unloading, reloading, residual;
    };
    for (const Case& c : {Case{"hard_on_soft_r1.csv", 0.044, 0.040, 0.026, 0.018},
                          Case{"hard_on_soft_r4.csv", 0.043, 0.035, 0.035, 0.013}}) {
        const Errors rule = run_case(c.file, "fit", {}, EPC_FEM_PAIRS_DIR);
        EXPECT_GE(rule.full_unloadings, 3) << c.file;
        EXPECT_LE(rule.loading_raw, c.loading) << c.file;
        EXPECT_LE(rule.unloading, c.unloading) << c.file;
        EXPECT_LE(rule.reloading, c.reloading) << c.file;
        EXPECT_LE(rule.residual, c.residual) << c.file;
        const Errors plain = run_case(c.file, "fit", {0.0, 0.0, 1.0}, EPC_FEM_PAIRS_DIR);
        EXPECT_GT(plain.loading_raw, 2 * rule.loading_raw) << c.file;
        EXPECT_GT(plain.unloading, 2 * rule.unloading) << c.file;
    }
}

// Held out (chosen before any pair run, not read by the fit): an elastic sphere 20 times stiffer, half the radius,
// on a soft one of E/σ_y = 300 (hard_on_soft_r2_e300). The targets are loading, unloading and re-loading 3 %,
// residual overlap 4 %; measured with the final constants (looked at once before, at k = 2.55 and the plain mapping,
// which decided nothing: the fit rule did): loading 3.50 % raw (2.89 % against the trend), unloading 3.08 %,
// re-loading 1.38 % of F_max, residual 1.21 % (the plain mapping: 4.8, 4.7, 2.4, 1.9 %). Loading and unloading miss
// the targets by 0.5 and 0.1 points. Bounds: measured plus 10 % and 0.2 points.
TEST(RathbonePairsHeldOut, HardOnSoftHalfRadiusE300) {
    const Errors e = run_case("hard_on_soft_r2_e300.csv", "holdout", {}, EPC_FEM_PAIRS_DIR);
    EXPECT_GE(e.full_unloadings, 3);
    EXPECT_LE(e.loading_raw, 0.041);
    EXPECT_LE(e.unloading, 0.036);
    EXPECT_LE(e.reloading, 0.018);
    EXPECT_LE(e.residual, 0.016);
}

// The pair rule as docs/physics.md "Pairs" states it, against the plain mapping of the same law: on virgin loading
// F_rule/F_plain = 1 + k ι δ/R* (ι = R_s/(R_s + R_o) for an elastic other body), and after a turning point the
// elastic recovery δ_m − δ_res is C(δ_m)^n times the plain one.
TEST(RathbonePairs, PairRuleIsTheStatedLoadFactorAndRecovery) {
    using namespace epcontact::calibration;
    const lawref::Body soft{200e9, 0.3, 2e9}, hard{4e12, 0.3, 4e12};
    const double Rs = 2e-3, Ro = 0.5e-3, R = Rs * Ro / (Rs + Ro);  // soft sphere (material1) 2 mm, hard 0.5 mm
    const double share = Rs / (Rs + Ro) * (1.0 - (2e9 / 4e12));
    auto rule = lawref::make_law(EPC_LAW_RATHBONE, lawref::Pair{soft, false, hard}, {0.0, Rs / Ro});
    auto plain = lawref::make_law(EPC_LAW_RATHBONE, lawref::Pair{soft, false, hard}, {0.0, Rs / Ro, 1.0});
    const double dy = lawref::scales(plain.get(), R).yield_overlap;
    for (double x : {0.5, 1.0, 3.0, 20.0, 80.0, 150.0}) {
        const double d = x * dy, C = 1.0 + RATHBONE2_PAIR_LOAD * share * std::min(d / R, RATHBONE2_RATIO_HOLD);
        EXPECT_NEAR(lawref::virgin(rule.get(), R, d).force / lawref::virgin(plain.get(), R, d).force, C, 1e-12) << x;
    }
    for (double xm : {20.0, 100.0}) {
        auto a = lawref::make_contact(rule.get(), R), b = lawref::make_contact(plain.get(), R);
        const double dm = xm * dy;
        lawref::update(a.get(), dm);
        lawref::update(b.get(), dm);
        lawref::update(a.get(), 0.999 * dm);
        lawref::update(b.get(), 0.999 * dm);
        const double res_rule = lawref::get_state(rule.get(), a.get())[0];
        const double res_plain = lawref::get_state(plain.get(), b.get())[0];
        const double C = 1.0 + RATHBONE2_PAIR_LOAD * share * std::min(dm / R, RATHBONE2_RATIO_HOLD);
        EXPECT_NEAR((dm - res_rule) / (dm - res_plain), std::pow(C, RATHBONE2_PAIR_RECOVERY_EXPONENT), 1e-9) << xm;
    }
}

// Where the indentation share is 0 the pair rule changes nothing, bit for bit: a sphere on a flat, two identical
// spheres of any radii, two materials of one yield pressure.
TEST(RathbonePairs, ZeroIndentationShareIsThePlainMappingBitForBit) {
    const lawref::Body steel{210e9, 0.3, 700e6}, stiff{630e9, 0.3, 700e6};
    const std::vector<std::pair<lawref::Pair, double>> pairs = {
        {lawref::steel_on_flat(), 1.0}, {lawref::Pair{steel, false, steel}, 1.0},
        {lawref::Pair{steel, false, steel}, 4.0}, {lawref::Pair{steel, false, stiff}, 0.3}};
    for (const auto& [pair, ratio] : pairs) {
        auto rule = lawref::make_law(EPC_LAW_RATHBONE, pair, {0.0, ratio});
        auto plain = lawref::make_law(EPC_LAW_RATHBONE, pair, {0.0, ratio, 1.0});
        const double R = 1e-3, dy = lawref::scales(plain.get(), R).yield_overlap;
        auto a = lawref::make_contact(rule.get(), R), b = lawref::make_contact(plain.get(), R);
        for (double x : {0.5, 3.0, 50.0, 40.0, 30.0, 45.0, 60.0, 10.0, 0.0, 200.0, 150.0}) {
            const lawref::Sample sa = lawref::update(a.get(), x * dy), sb = lawref::update(b.get(), x * dy);
            EXPECT_EQ(sa.force, sb.force) << ratio << " " << x;
            EXPECT_EQ(sa.stiffness, sb.stiffness) << ratio << " " << x;
        }
        EXPECT_EQ(lawref::get_state(rule.get(), a.get()), lawref::get_state(plain.get(), b.get()));
    }
}

TEST(RathbonePairs, RadiusRatioMustBePositiveAndFinite) {
    const lawref::Body soft{200e9, 0.3, 2e9}, hard{4e12, 0.3, 4e12};
    for (double bad : {-1.0, std::nan(""), HUGE_VAL, 2e6}) {
        EXPECT_EQ(lawref::create_status(EPC_LAW_RATHBONE, lawref::Pair{soft, false, hard}, {0.0, bad}),
                  EPC_ERR_INVALID_ARGUMENT)
            << bad;
        EXPECT_NE(std::string(epc_last_error()).find("radius_ratio"), std::string::npos) << epc_last_error();
    }
}

// The calibration parameter: 0 selects the newest set (2), bit for bit; 1 is a different curve (the 0.1.0 one).
TEST(RathboneCalibration, ZeroIsTheNewestAndOneDiffers) {
    const lawref::Pair steel = lawref::steel_on_flat();
    auto newest = lawref::make_law(EPC_LAW_RATHBONE, steel, {0.0});
    auto two = lawref::make_law(EPC_LAW_RATHBONE, steel, {2.0});
    auto one = lawref::make_law(EPC_LAW_RATHBONE, steel, {1.0});
    auto plain = lawref::make_law(EPC_LAW_RATHBONE, steel);
    const double R = 2e-3, dy = lawref::scales(plain.get(), R).yield_overlap;
    auto a = lawref::make_contact(newest.get(), R), b = lawref::make_contact(two.get(), R),
         c = lawref::make_contact(one.get(), R), d = lawref::make_contact(plain.get(), R);
    int differ = 0;
    for (double x : {0.5, 3.0, 20.0, 12.0, 8.0, 15.0, 30.0, 0.0, 40.0}) {
        const lawref::Sample sa = lawref::update(a.get(), x * dy), sb = lawref::update(b.get(), x * dy),
                             sc = lawref::update(c.get(), x * dy), sd = lawref::update(d.get(), x * dy);
        EXPECT_EQ(sa.force, sb.force);
        EXPECT_EQ(sa.stiffness, sb.stiffness);
        EXPECT_EQ(sa.force, sd.force);
        differ += sc.force != sa.force ? 1 : 0;
    }
    EXPECT_GE(differ, 6);
    int32_t k = -1;
    ASSERT_EQ(epc_law_parameter_index(EPC_LAW_RATHBONE, "calibration", &k), EPC_OK) << epc_last_error();
    EXPECT_EQ(k, 0);
    EXPECT_EQ(lawref::create_status(EPC_LAW_RATHBONE, steel, {3.0}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_EQ(lawref::create_status(EPC_LAW_RATHBONE, steel, {1.5}), EPC_ERR_INVALID_ARGUMENT);
    EXPECT_NE(std::string(epc_last_error()).find("calibration"), std::string::npos) << epc_last_error();
}

// C¹ at yield; below yield Hertz times the finite-sphere term, within the FEM's elastic range of the softest case.
TEST(RathboneCalibration, SetTwoIsC1AtYieldAndFollowsTheFemBelowIt) {
    const FemCase fem = epc_test::read_fem_case(EPC_FEM_HEMISPHERE_DIR, "r30_nu30.csv");
    const double E = fem.number("E_Pa"), nu = fem.number("nu"), sy = fem.number("sigma_y_Pa"), R = fem.number("R_m");
    auto law = lawref::make_law(EPC_LAW_RATHBONE, lawref::Pair{{E, nu, sy}, true, {0, 0, 0}});
    const double dy = lawref::scales(law.get(), R).yield_overlap;
    const lawref::Sample below = lawref::virgin(law.get(), R, dy * (1 - 1e-9)),
                         above = lawref::virgin(law.get(), R, dy * (1 + 1e-9));
    EXPECT_NEAR(above.force / below.force, 1.0, 1e-8);
    EXPECT_NEAR(above.stiffness / below.stiffness, 1.0, 1e-7);
    for (const FemPoint& p : fem.points) {
        if (p.phase != "loading" || p.overlap < 0.2 * dy || p.overlap > dy) continue;
        const double f = lawref::virgin(law.get(), R, p.overlap).force;
        EXPECT_NEAR(f / p.force, 1.0, 0.015) << p.overlap / dy;
        const double hertz = lawref::hertz_force(E / (1 - nu * nu), R, p.overlap);
        EXPECT_GT(f, hertz) << "the finite-sphere term raises the elastic range above Hertz (centre approach)";
    }
}

// Beyond the data: overlaps up to R*, materials far outside the calibrated box (E/σ_y 10–10⁴, ν 0.05–0.49).
// The virgin curve rises and stays finite with a stiffness that matches its slope; every load–unload–reload cycle,
// to maxima up to 0.9 R*, returns at most the work put in (no energy created) and gives finite forces.
TEST(RathboneCalibration, SetTwoBeyondTheDataCreatesNoEnergyAndNoNan) {
    for (double ratio : {10.0, 30.0, 300.0, 3000.0, 1e4})
        for (double nu : {0.05, 0.3, 0.49}) {
            const double E = 200e9, R = 1e-3;
            auto law = lawref::make_law(EPC_LAW_RATHBONE, lawref::Pair{{E, nu, E / ratio}, true, {0, 0, 0}});
            const double dy = lawref::scales(law.get(), R).yield_overlap;
            const std::string at = "E/sy " + std::to_string(ratio) + " nu " + std::to_string(nu);
            double previous = 0;
            for (int i = 1; i <= 400; ++i) {
                const double d = R * std::pow(10.0, -7 + 7.0 * i / 400.0);  // 1e-7 R .. R
                const lawref::Sample s = lawref::virgin(law.get(), R, d);
                ASSERT_TRUE(std::isfinite(s.force) && std::isfinite(s.stiffness) && s.stiffness > 0) << at;
                EXPECT_GT(s.force, previous) << at << " delta/R " << d / R;
                previous = s.force;
            }
            for (double peak : {1.5 * dy, 5 * dy, 50 * dy, 500 * dy, 0.05 * R, 0.3 * R, 0.9 * R}) {
                if (peak > 0.9 * R) continue;
                auto c = lawref::make_contact(law.get(), R);
                // 0 → peak → 0.3 peak → peak → 0 in small steps; trapezoidal work in and out.
                const std::array<double, 5> legs{0.0, peak, 0.3 * peak, peak, 0.0};
                double work = 0, last_d = 0, last_f = 0, work_in = 0;
                for (size_t leg = 1; leg < legs.size(); ++leg)
                    for (int k = 1; k <= 2000; ++k) {
                        const double d = legs[leg - 1] + (legs[leg] - legs[leg - 1]) * k / 2000.0;
                        const lawref::Sample s = lawref::update(c.get(), d);
                        ASSERT_TRUE(std::isfinite(s.force) && s.force >= 0) << at << " peak/R " << peak / R;
                        const double dw = 0.5 * (s.force + last_f) * (d - last_d);
                        work += dw;
                        if (dw > 0) work_in += dw;
                        last_d = d;
                        last_f = s.force;
                    }
                EXPECT_GE(work, -1e-6 * work_in) << at << " peak/R " << peak / R << ": energy created";
            }
        }
}
