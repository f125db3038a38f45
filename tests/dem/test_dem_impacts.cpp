// DEM validation of the Rathbone-type law: repeated impacts of two identical spheres on one contact (the
// second impact re-loads the contact the first one deformed) and the restitution-versus-velocity curve of a sphere
// on a rigid wall, against expectations derived from HELD-OUT CalculiX cases (role "holdout", used by no fit), with
// Thornton (1997) beside it. Everything goes through the public C header. Two FEM references, each against the
// calibration fitted to it:
//  * core/calibration/fem_hemisphere (whole hemisphere, finite strain, δ = approach of the centre: the overlap a DEM
//    code computes), r60_nu22 = E/σ_y 60, ν 0.22 (maxima 5, 20, 50, 69.5 δ_y = δ/R 0.1) and r150_nu35 = E/σ_y 150,
//    ν 0.35 (5, 20, 50, 100, 150, 422 δ_y = δ/R 0.1), against rathbone's default, calibration 0 (= 2);
//  * core/calibration/fem_data (truncated region, small strain, compliance-corrected overlap), r200_nu30 and
//    r300_nu25 (5, 20, 50, 100 δ_y), against calibration 1 (the constants of 0.1.0, fitted to it), kept so that the
//    0.1.0 law stays validated against the data it was built from.
//
// References (none is an output of the code under test):
//  * FEM, by quasi-static energy balance. The FEM is an elastic–perfectly plastic sphere on a rigid flat, loaded to
//    the maxima of its header, fully unloaded after each maximum and re-loaded along the unloading branch past it.
//    With W_load(δ_m) = ∫_0^{δ_m} F_virgin dδ and W_unl(δ_m) = the work the unloading branch from δ_m returns
//    (trapezoid on the FEM points), an impact with ½ m* v² = W_load(δ_m) reaches δ_m and rebounds with
//    e = √(W_unl/W_load). A further impact on the same contact with ½ m* v² = W_unl(δ_m1) + ∫_{δ_m1}^{δ_m2} F_virgin
//    re-loads along the first unloading branch (taking its work back), goes on up the virgin curve to δ_m2 and
//    rebounds with e2 = √(W_unl(δ_m2) / KE2): exactly the FEM's load path. Quasi-static: inertia inside the spheres
//    (waves) and rate effects are ignored, as every DEM contact law does. Quadrature: halving the FEM point density
//    changes the integrals by ≤ 0.5 % (sawtooth included), so the trapezoid on all points is good to ≈ 0.15 %.
//  * Two identical spheres are the symmetric problem: the mid-plane is a frictionless rigid flat for each sphere, so
//    at the same force the total overlap is twice the single-sphere overlap and the contact work is twice the
//    sphere-on-flat work (Hertz check: E* = E′/2, R* = R/2 give F = (4/3)(E′/2)√(R/2) δ^{3/2} = (4/3)E′√R (δ/2)^{3/2}).
//    With m* = m/2 the pair's relative motion m* δ̈ = −F(δ) is, for δ = 2δ_f, the sphere-on-flat motion m δ̈_f =
//    −F_f(δ_f): the pair at relative speed 2v is the sphere on the wall at v, step for step. (For the hemisphere FEM
//    δ_f is the approach of one centre to the mid-plane, so 2δ_f is the change of the centre distance.)
//  * The DEM's own energy balance: the relative kinetic energy lost in an impact must equal the area enclosed by the
//    law's own quasi-static curve along the same path (computed on a separate handle, 2·10^5 trapezoid steps per
//    segment), to 1e-5 of the impact energy.
//  * Thornton's law integrates in closed form (linear plastic line, Hertzian unloading on R_un, Rathbone et al. 2015
//    Eqs. 1–3, docs/physics.md "thornton"): the DEM must reproduce its δ_max and e to 1e-4 — a check of the integrator
//    independent of the Rathbone law.
//
// Tolerances against the FEM, a priori from each calibration's held-out errors in core/calibration/README.md; a force
// error f at a given energy moves δ_max by ≈ f/(1 + n), n ≈ 1.2–1.5 the local exponent; e² = W_unl/W_in, where a
// loading error mostly cancels (it moves F_m and δ_m in opposite directions at fixed energy) and what remains is
// W_unl ∝ F_m (δ_m − δ_res)·shape: a residual-overlap error dρ enters W_unl times ρ/(1 − ρ), a shape error of s F_max
// on a branch enclosing ≈ 0.43 F_m u_m moves W_unl by ≈ s/0.43.
//  * fem_data, calibration 1 (loading ≤ 2.5 % raw, residual ≤ 0.8 %, unloading shape ≤ 1.9 % of F_max): δ_max within
//    2.5 % (≤ 1.1 % expected), e within 4 % (residual 0.8 % at ρ ≈ 0.72 → 2 % in W_unl → 1 % in e; shape ≈ 2 % in e).
//  * fem_hemisphere, calibration 0 = 2, up to 150 δ_y (loading ≤ 0.4 % of the trend and 1.6 % raw at r60_nu22, ≤ 0.7 %
//    of the trend and 1.7 % raw at r150_nu35 to 150 δ_y; residual ≤ 2.3 % at ρ = 0.26 (5 δ_y), ≤ 0.96 % at
//    ρ = 0.53–0.81; unloading shape ≤ 1.8 % of F_max): δ_max within 2.5 % (≤ 0.8 % expected), e within 4 % (residual
//    ≤ 0.4 % at 5 δ_y, ≤ 0.7 % at 150 δ_y (0.31 % × 4.3) in e; shape ≤ 2.1 % in e).
//  * Impacts beyond the fitted range (a maximum above the largest fit-case maximum, 100 δ_y for fem_data, 203 δ_y for
//    fem_hemisphere: r150_nu35's last cycle at 422 δ_y) are an extrapolation of the law: its documented errors there
//    (residual −6.35 % at ρ = 0.91, i.e. × 10.6 in W_unl, loading +2.7 %) put e up to ≈ 35 % off and δ_max ≈ 1 %
//    off. Asserted there: δ_max within 5 %, e within 40 %, and everything that does not depend on the law's
//    accuracy (energy balance, Thornton's closed form, symmetry, re-loading retracing the previous unloading).
// Run time: a few seconds (≈ 4000 steps per contact, dt = t_Hertz/4000 at the fastest impact of a sequence).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dem_support.hpp"

#ifndef EPC_CLI_PATH
#error "EPC_CLI_PATH must name the epcontact command-line tool"
#endif
#ifndef EPC_FEM_DATA_DIR
#error "EPC_FEM_DATA_DIR must name core/calibration/fem_data"
#endif
#ifndef EPC_FEM_HEMISPHERE_DIR
#error "EPC_FEM_HEMISPHERE_DIR must name core/calibration/fem_hemisphere"
#endif

using namespace dem;

namespace {

constexpr double kDensity = 7850.0;  // kg/m³; only sets the velocity scale (KE = ½ m* v²)
// Velocity Verlet at dt = t_H/4000 conserves energy to O((ω dt)²) ≈ (π/4000)² ≈ 6e-7 of the impact energy for a smooth
// force; the kinks of the law (yield, turning point, opening) add errors of the same order. 1e-5 leaves margin.
constexpr double kEnergyBalanceTolerance = 1e-5;
constexpr int kPathSteps = 200000;
// The FEM maxima are nominal to a few % (the last increment lands where it lands): DemFemReference asserts 6 %.
constexpr double kNominalSlack = 0.06;

// One FEM reference and the calibration compared with it (the tolerances are derived in the header comment).
struct Reference {
    const char* folder;
    const char* label;
    std::array<const char*, 2> held_out;
    double calibration;       // rathbone's (and fem_table's) calibration parameter
    double fitted_limit;      // δ_y: the largest maximum of a fit case of this reference
    double delta_max_tolerance, restitution_tolerance;
    double reloading_shape_tolerance;  // F/F_max at the same δ/δ_max, DEM re-loading against the FEM's
    // Beyond fitted_limit (an extrapolation of the law):
    double delta_max_tolerance_beyond, restitution_tolerance_beyond;

    bool in_fitted_range(double max_overlap_over_dy) const {
        return max_overlap_over_dy <= fitted_limit * (1 + kNominalSlack);
    }
};

// Re-loading shape: fem_data — the 2 % re-loading bound of tests/laws/test_rathbone.cpp (held-out measured ≤ 1.43 %);
// fem_hemisphere — 2.7 %, the larger held-out re-loading bound of tests/laws/test_rathbone_hemisphere.cpp (1.8 % / 2.7 %;
// README: measured 1.4 % / 2.2 %, which includes the loading error at δ_max that a shape comparison divides out).
const Reference kHemisphere{EPC_FEM_HEMISPHERE_DIR, "fem_hemisphere, calibration 0", {"r60_nu22.csv", "r150_nu35.csv"},
                            0.0, 203.0, 0.025, 0.04, 0.027, 0.05, 0.40};
const Reference kFemData{EPC_FEM_DATA_DIR, "fem_data, calibration 1", {"r200_nu30.csv", "r300_nu25.csv"},
                         1.0, 100.0, 0.025, 0.04, 0.02, 0.05, 0.40};

double sphere_mass(const FemCase& fem) { return kDensity * 4.0 / 3.0 * M_PI * std::pow(fem.R, 3); }

double relative_error(double value, double reference) { return value / reference - 1.0; }

// One machine-readable line per impact, for bench/dem_summary.py (which writes the README's DEM figures):
// dem_row,<FEM folder>,<calibration>,<file>,<setting>,<impact>,<FEM δ_max/δ_y of one sphere>,<within the fitted
// range>,<rathbone δ_max error>,<rathbone e error>,<thornton δ_max error>,<thornton e error> (relative errors).
void print_row(const Reference& ref, const char* file, const char* setting, size_t impact, double x_fem, bool fitted,
               double rb_dmax, double rb_e, double th_dmax, double th_e) {
    const std::string folder(ref.folder);
    std::printf("dem_row,%s,%g,%s,%s,%zu,%.6g,%d,%.6e,%.6e,%.6e,%.6e\n", folder.substr(folder.rfind('/') + 1).c_str(),
                ref.calibration, file, setting, impact, x_fem, fitted ? 1 : 0, rb_dmax, rb_e, th_dmax, th_e);
}

// Linear interpolation of F(δ) on samples (sorted here by overlap).
double interpolate(std::vector<Point> curve, double overlap) {
    std::sort(curve.begin(), curve.end(), [](const Point& a, const Point& b) { return a.overlap < b.overlap; });
    if (overlap <= curve.front().overlap || overlap >= curve.back().overlap) return NAN;
    const auto hi = std::lower_bound(curve.begin(), curve.end(), overlap,
                                     [](const Point& p, double d) { return p.overlap < d; });
    const auto lo = hi - 1;
    return lo->force + (hi->force - lo->force) * (overlap - lo->overlap) / (hi->overlap - lo->overlap);
}

// A sequence of impacts on ONE contact (its handle keeps the plastic history between impacts: the deformation of
// the particles is permanent), integrated by the two-body DEM. Between impacts the bodies fly apart to a gap of
// max_overlap, and are then sent back at the next speed (as if returned by some other collision).
struct ImpactRun {
    std::vector<ImpactRecord> impacts;
    std::vector<double> residual;  // energy-balance residual per impact: (KE_in − KE_out − D_law)/KE_in
    double dt = 0, momentum_drift = 0;
};

ImpactRun run_sequence(const epc_law* law, const FemCase& fem, bool pair, const std::vector<double>& speeds) {
    const double mass = sphere_mass(fem);
    double radius_star = fem.R;
    if (pair) {
        EXPECT_EQ(epc_effective_radius(fem.R, fem.R, &radius_star), EPC_OK);
    }
    const double mass_star = pair ? 0.5 * mass : mass;
    const epc_law_scales sc = law_scales(law, radius_star);
    ImpactRun run;
    const double fastest = *std::max_element(speeds.begin(), speeds.end());
    run.dt = hertz_contact_time(mass_star, radius_star, sc.effective_modulus, fastest) / 4000.0;

    ContactPtr contact = make_contact(law, radius_star);
    const double gap = 0.01 * sc.yield_overlap;  // start just out of contact
    Body b1{-fem.R - gap, 0.0, fem.R, 1.0 / mass};
    Body b2 = pair ? Body{fem.R, 0.0, fem.R, 1.0 / mass} : Body{0.0, 0.0, 0.0, 0.0};
    Dem sim(contact.get(), b1, b2, run.dt);
    for (size_t k = 0; k < speeds.size(); ++k) {
        if (k > 0) {
            sim.fly_apart(run.impacts.back().max_overlap);
            if (::testing::Test::HasFatalFailure()) return run;
        }
        sim.set_approach(speeds[k]);
        run.impacts.push_back(sim.impact());
        if (pair) run.momentum_drift = std::max(run.momentum_drift, std::fabs(sim.momentum()) / (mass * speeds[k]));
    }
    // The law's own dissipation along the same overlap path (turning points = the DEM's sampled maxima).
    ContactPtr quasi = make_contact(law, radius_star);
    for (const ImpactRecord& r : run.impacts) {
        const double dissipated = path_work(quasi.get(), 0.0, r.max_overlap, kPathSteps) +
                                  path_work(quasi.get(), r.max_overlap, 0.0, kPathSteps);
        run.residual.push_back((r.kinetic_in - r.kinetic_out - dissipated) / r.kinetic_in);
    }
    return run;
}

ThorntonClosedForm thornton_of(const epc_law* law, double radius_star) {
    const epc_law_scales s = law_scales(law, radius_star);
    return ThorntonClosedForm{s.effective_modulus, s.yield_pressure, radius_star, s.yield_overlap, s.yield_force};
}

FemCase held_out_case(const Reference& ref, const char* file) {
    FemCase fem = read_fem_case(ref.folder, file);
    EXPECT_EQ(fem.header.at("role"), "holdout") << file;
    EXPECT_EQ(fem.unloadings.size(), fem.nominal_maxima.size()) << file << ": one full unloading per FEM maximum";
    return fem;
}

// Repeated impacts of two identical spheres reaching the FEM maxima unloadings[first..last] in turn (last < 0: the
// last maximum of the path).
void check_repeated_impacts(const Reference& ref, const char* file, int first, int last) {
    const FemCase fem = held_out_case(ref, file);
    ASSERT_FALSE(::testing::Test::HasFailure());
    if (last < 0) last = static_cast<int>(fem.unloadings.size()) - 1;
    const double mass_star = 0.5 * sphere_mass(fem), dy_flat = fem.delta_y;
    const std::vector<Expected> expected = fem_expectations(fem, first, last, 2.0);  // the pair: 2δ, 2W
    std::vector<double> speeds, wall_speeds, kinetic;
    for (const Expected& x : expected) {
        speeds.push_back(std::sqrt(2 * x.kinetic_in / mass_star));
        wall_speeds.push_back(0.5 * speeds.back());  // the half problem: the sphere on the mid-plane at v/2
        kinetic.push_back(x.kinetic_in);
    }
    const double cal = ref.calibration;
    auto rathbone = make_law(EPC_LAW_RATHBONE, fem, true, cal), thornton = make_law(EPC_LAW_THORNTON, fem, true, cal);
    auto rathbone_wall = make_law(EPC_LAW_RATHBONE, fem, false, cal);
    auto thornton_wall = make_law(EPC_LAW_THORNTON, fem, false, cal);
    const ImpactRun rb = run_sequence(rathbone.get(), fem, true, speeds);
    const ImpactRun th = run_sequence(thornton.get(), fem, true, speeds);
    const ImpactRun rb_wall = run_sequence(rathbone_wall.get(), fem, false, wall_speeds);
    const ImpactRun th_wall = run_sequence(thornton_wall.get(), fem, false, wall_speeds);
    ASSERT_FALSE(::testing::Test::HasFatalFailure());
    ASSERT_EQ(rb.impacts.size(), expected.size());
    const std::vector<Expected> th_closed = thornton_of(thornton.get(), fem.R / 2).impacts(kinetic);

    std::printf("\n%s (%s), two identical spheres (R = %g m, m* = %.4g kg, dt = %.3g s): %zu impacts on one contact\n",
                file, ref.label, fem.R, mass_star, rb.dt, expected.size());
    std::printf("imp v_rel[m/s] | FEM dmax/dy_f  e     | rathbone dmax/dy_f (err)   e (err)        | thornton dmax/dy_f "
                "(err)    e (err)        | energy residual rb, th | steps rb\n");
    for (size_t k = 0; k < expected.size(); ++k) {
        const ImpactRecord &r = rb.impacts[k], &t = th.impacts[k];
        const Expected& x = expected[k];
        const double rb_dmax = relative_error(r.max_overlap, x.max_overlap), rb_e = relative_error(r.restitution, x.restitution);
        const double th_dmax = relative_error(t.max_overlap, x.max_overlap), th_e = relative_error(t.restitution, x.restitution);
        const bool fitted = ref.in_fitted_range(x.max_overlap / 2 / dy_flat);
        std::printf("%2zu  %9.4f | %7.2f     %.4f | %7.2f (%+6.2f%%)   %.4f (%+6.2f%%) | %7.2f (%+7.2f%%)   %.4f (%+6.2f%%) "
                    "| %+.1e, %+.1e | %lld%s\n",
                    k + 1, speeds[k], x.max_overlap / 2 / dy_flat, x.restitution, r.max_overlap / 2 / dy_flat,
                    100 * rb_dmax, r.restitution, 100 * rb_e, t.max_overlap / 2 / dy_flat, 100 * th_dmax, t.restitution,
                    100 * th_e, rb.residual[k], th.residual[k], static_cast<long long>(r.steps),
                    fitted ? "" : "  (beyond the fitted range)");
        print_row(ref, file, first == 0 ? "pair_path" : "pair_20_50", k + 1,
                  x.max_overlap / 2 / dy_flat, fitted, rb_dmax, rb_e, th_dmax, th_e);
        SCOPED_TRACE(std::string(file) + " impact " + std::to_string(k + 1));
        // The Rathbone-type law against the FEM.
        EXPECT_LE(std::fabs(rb_dmax), fitted ? ref.delta_max_tolerance : ref.delta_max_tolerance_beyond);
        EXPECT_LE(std::fabs(rb_e), fitted ? ref.restitution_tolerance : ref.restitution_tolerance_beyond);
        // Thornton is the law this one replaces: its linear plastic line is far too soft (README: 66 % low), so
        // its δ_max is far off; Rathbone must be the closer of the two for δ_max and e.
        EXPECT_LT(std::fabs(rb_dmax), std::fabs(th_dmax));
        if (fitted) EXPECT_LT(std::fabs(rb_e), std::fabs(th_e));
        // The DEM integration itself: energy balance against each law's own curve, and Thornton's closed form.
        EXPECT_LE(std::fabs(rb.residual[k]), kEnergyBalanceTolerance);
        EXPECT_LE(std::fabs(th.residual[k]), kEnergyBalanceTolerance);
        EXPECT_NEAR(t.max_overlap, th_closed[k].max_overlap, 1e-4 * th_closed[k].max_overlap);
        EXPECT_NEAR(t.restitution, th_closed[k].restitution, 1e-4);
        // Symmetry: the pair at v is the sphere on a rigid flat at v/2 with half the overlap, step for step.
        EXPECT_NEAR(r.max_overlap, 2 * rb_wall.impacts[k].max_overlap, 1e-9 * r.max_overlap);
        EXPECT_NEAR(r.restitution, rb_wall.impacts[k].restitution, 1e-9);
        EXPECT_NEAR(t.max_overlap, 2 * th_wall.impacts[k].max_overlap, 1e-9 * t.max_overlap);
        EXPECT_NEAR(t.restitution, th_wall.impacts[k].restitution, 1e-9);
    }
    EXPECT_LE(rb.momentum_drift, 1e-12);  // equal and opposite forces: the centre of mass stays at rest

    // Re-loading of each later impact retraces the previous impact's unloading branch below its maximum.
    for (size_t k = 1; k < rb.impacts.size(); ++k) {
        const ImpactRecord &previous = rb.impacts[k - 1], &now = rb.impacts[k];
        int compared = 0;
        double worst = 0;
        for (const Point& p : now.approach) {
            if (p.overlap >= previous.max_overlap) continue;
            const double f = interpolate(previous.recession, p.overlap);
            if (std::isnan(f)) continue;
            worst = std::max(worst, std::fabs(p.force - f) / previous.max_force);
            ++compared;
        }
        EXPECT_GT(compared, 100) << "impact " << k + 1 << " should re-load below the previous maximum";
        EXPECT_LE(worst, 1e-4) << "impact " << k + 1;  // linear interpolation between steps only
        // ... and against the FEM re-loading of the same cycle, by shape: the DEM's turning point is where ITS energy
        // ran out (δ_max within the tolerance above, not the FEM's), and the unloading branch is steep (u_m ≈
        // 0.1–0.7 δ_m), so forces at the same δ would mostly measure that shift. Compared instead: F/F_max at the same
        // δ/δ_max (each curve by its own maximum; pair: overlap 2δ), within the reference's re-loading-shape bound.
        const FemUnloading& cycle = fem.unloadings[first + k - 1];
        if (!ref.in_fitted_range(cycle.max_overlap / dy_flat)) continue;
        double worst_fem = 0;
        int compared_fem = 0;
        for (const Point& p : cycle.reloading) {
            if (p.force <= 0 || p.overlap >= cycle.max_overlap) continue;
            const double f = interpolate(now.approach, p.overlap / cycle.max_overlap * previous.max_overlap);
            if (std::isnan(f)) continue;
            worst_fem = std::max(worst_fem, std::fabs(f / previous.max_force - p.force / cycle.max_force));
            ++compared_fem;
        }
        EXPECT_GE(compared_fem, 5) << "impact " << k + 1;
        EXPECT_LE(worst_fem, ref.reloading_shape_tolerance) << "impact " << k + 1;
        std::printf("impact %zu re-loading: %d DEM steps below the previous maximum, max |F - F_unload,prev| = %.1e "
                    "F_max; shape vs FEM re-loading (%d points) max %.2f%% of F_max\n",
                    k + 1, compared, worst, compared_fem, 100 * worst_fem);
    }
}

// The FEM-derived reference itself: the held-out paths have one full unloading per maximum of the header, and the
// FEM re-loading gives back the work of the unloading before it (what the re-impact expectation assumes).
void check_fem_reference(const Reference& ref) {
    for (const char* file : ref.held_out) {
        const FemCase fem = held_out_case(ref, file);
        ASSERT_FALSE(::testing::Test::HasFailure());
        ASSERT_GE(fem.unloadings.size(), 4u) << file;
        for (size_t k = 0; k < fem.unloadings.size(); ++k) {
            const FemUnloading& u = fem.unloadings[k];
            const double nominal = fem.nominal_maxima[k];
            EXPECT_NEAR(u.max_overlap / fem.delta_y, nominal, kNominalSlack * nominal) << file;
            const double w_load = fem.load_work(u.max_overlap), w_unl = FemCase::unload_work(u);
            EXPECT_GT(w_unl, 0.0);
            EXPECT_LT(w_unl, w_load);
            if (!u.reloading.empty()) {
                const double w_rel = FemCase::reload_work(u);
                // Both by trapezoid on different (sparser for re-loading) points: 1.5 % covers the quadrature.
                EXPECT_NEAR(w_rel, w_unl, 0.015 * w_unl) << file << " cycle " << u.cycle;
                std::printf("%s (%s) max %.1f dy: W_load %.4g J, W_unl %.4g J, W_reload %.4g J (%+.2f%%), e_FEM %.4f\n",
                            file, ref.label, u.max_overlap / fem.delta_y, w_load, w_unl, w_rel,
                            100 * (w_rel / w_unl - 1), std::sqrt(w_unl / w_load));
            } else {
                std::printf("%s (%s) max %.1f dy: W_load %.4g J, W_unl %.4g J, e_FEM %.4f\n", file, ref.label,
                            u.max_overlap / fem.delta_y, w_load, w_unl, std::sqrt(w_unl / w_load));
            }
        }
    }
}

// The pair law of the library for two identical spheres is the symmetric half problem (quasi-static, no DEM).
void check_pair_law(const Reference& ref) {
    for (const char* file : ref.held_out) {
        const FemCase fem = read_fem_case(ref.folder, file);
        double radius_star = 0;
        ASSERT_EQ(epc_effective_radius(fem.R, fem.R, &radius_star), EPC_OK);
        EXPECT_DOUBLE_EQ(radius_star, fem.R / 2);
        for (int32_t id : {EPC_LAW_RATHBONE, EPC_LAW_THORNTON, EPC_LAW_FEM_TABLE}) {
            auto pair = make_law(id, fem, true, ref.calibration), wall = make_law(id, fem, false, ref.calibration);
            const epc_law_scales sp = law_scales(pair.get(), radius_star), sw = law_scales(wall.get(), fem.R);
            const double e_prime = fem.E / (1 - fem.nu * fem.nu);
            EXPECT_NEAR(sw.effective_modulus, e_prime, 1e-12 * e_prime);
            EXPECT_NEAR(sp.effective_modulus, e_prime / 2, 1e-12 * e_prime);
            EXPECT_NEAR(sw.yield_overlap, fem.delta_y, 1e-9 * fem.delta_y);  // the FEM header's δ_y
            EXPECT_NEAR(sw.yield_force, fem.F_y, 1e-9 * fem.F_y);
            EXPECT_NEAR(sp.yield_overlap, 2 * fem.delta_y, 2e-9 * fem.delta_y);
            EXPECT_NEAR(sp.yield_force, fem.F_y, 1e-9 * fem.F_y);
            // Along the FEM's own path (loading, unloadings, re-loadings): F_pair(2δ) = F_wall(δ).
            ContactPtr cp = make_contact(pair.get(), radius_star), cw = make_contact(wall.get(), fem.R);
            double worst = 0;
            for (const FemPoint& p : fem.points) {
                const double fp = update(cp.get(), 2 * p.overlap), fw = update(cw.get(), p.overlap);
                worst = std::max(worst, std::fabs(fp - fw) / std::max(fw, fem.F_y));
            }
            EXPECT_LE(worst, 1e-12) << file << " law " << id << " (" << ref.label << ")";
        }
    }
}

// A sphere on a rigid wall: restitution against impact velocity, fresh contact for every impact.
void check_wall_restitution(const Reference& ref) {
    for (const char* file : ref.held_out) {
        const FemCase fem = held_out_case(ref, file);
        ASSERT_FALSE(::testing::Test::HasFailure());
        const double mass = sphere_mass(fem);
        auto rathbone = make_law(EPC_LAW_RATHBONE, fem, false, ref.calibration);
        auto thornton = make_law(EPC_LAW_THORNTON, fem, false, ref.calibration);
        // Yield velocity: ½ m V_y² = ∫_0^{δ_y} Hertz = (2/5) F_y δ_y (FEM header's F_y, δ_y).
        const double v_yield = std::sqrt(0.8 * fem.F_y * fem.delta_y / mass);

        // (1) At the FEM maxima.
        std::vector<double> fem_speeds, fem_e;  // those within the fitted range
        std::printf("\n%s (%s), sphere on a rigid wall (R = %g m, m = %.4g kg, V_y = %.4g m/s)\n", file, ref.label,
                    fem.R, mass, v_yield);
        std::printf("v[m/s]   v/V_y  | FEM dmax/dy  e     | rathbone dmax/dy (err)   e (err)        | thornton dmax/dy "
                    "(err)     e (err)        | energy residual rb, th\n");
        for (int k = 0; k < static_cast<int>(fem.unloadings.size()); ++k) {
            const Expected x = fem_expectations(fem, k, k, 1.0)[0];
            const double v = std::sqrt(2 * x.kinetic_in / mass);
            const bool fitted = ref.in_fitted_range(x.max_overlap / fem.delta_y);
            if (fitted) {
                fem_speeds.push_back(v);
                fem_e.push_back(x.restitution);
            }
            const ImpactRun rb = run_sequence(rathbone.get(), fem, false, {v});
            const ImpactRun th = run_sequence(thornton.get(), fem, false, {v});
            ASSERT_FALSE(::testing::Test::HasFatalFailure());
            const ImpactRecord &r = rb.impacts[0], &t = th.impacts[0];
            const double rb_dmax = relative_error(r.max_overlap, x.max_overlap), rb_e = relative_error(r.restitution, x.restitution);
            const double th_dmax = relative_error(t.max_overlap, x.max_overlap), th_e = relative_error(t.restitution, x.restitution);
            std::printf("%7.4f %7.2f | %7.2f     %.4f | %7.2f (%+6.2f%%)   %.4f (%+6.2f%%) | %7.2f (%+7.2f%%)   %.4f (%+6.2f%%) "
                        "| %+.1e, %+.1e%s\n",
                        v, v / v_yield, x.max_overlap / fem.delta_y, x.restitution, r.max_overlap / fem.delta_y,
                        100 * rb_dmax, r.restitution, 100 * rb_e, t.max_overlap / fem.delta_y, 100 * th_dmax,
                        t.restitution, 100 * th_e, rb.residual[0], th.residual[0],
                        fitted ? "" : "  (beyond the fitted range)");
            print_row(ref, file, "wall", k + 1, x.max_overlap / fem.delta_y, fitted, rb_dmax, rb_e, th_dmax, th_e);
            SCOPED_TRACE(std::string(file) + " FEM maximum " + std::to_string(k));
            EXPECT_LE(std::fabs(rb_dmax), fitted ? ref.delta_max_tolerance : ref.delta_max_tolerance_beyond);
            EXPECT_LE(std::fabs(rb_e), fitted ? ref.restitution_tolerance : ref.restitution_tolerance_beyond);
            EXPECT_LT(std::fabs(rb_dmax), std::fabs(th_dmax));
            if (fitted) EXPECT_LT(std::fabs(rb_e), std::fabs(th_e));
            EXPECT_LE(std::fabs(rb.residual[0]), kEnergyBalanceTolerance);
            EXPECT_LE(std::fabs(th.residual[0]), kEnergyBalanceTolerance);
            const Expected closed = thornton_of(thornton.get(), fem.R).impacts({x.kinetic_in})[0];
            EXPECT_NEAR(t.max_overlap, closed.max_overlap, 1e-4 * closed.max_overlap);
            EXPECT_NEAR(t.restitution, closed.restitution, 1e-4);
        }

        // (2) A sweep from just below V_y to the velocity of the last FEM maximum within the fitted range (log-spaced).
        std::vector<double> sweep{0.9 * v_yield};
        const int n = 12;
        for (int k = 0; k <= n; ++k) sweep.push_back(v_yield * std::pow(fem_speeds.back() / v_yield, double(k) / n));
        std::printf("sweep: v[m/s]  v/V_y   e_rathbone  e_thornton  dmax_rb/dy  dmax_th/dy  FEM bracket of e\n");
        double previous_rb = 2, previous_th = 2;
        for (size_t k = 0; k < sweep.size(); ++k) {
            const double v = sweep[k];
            const ImpactRun rb = run_sequence(rathbone.get(), fem, false, {v});
            const ImpactRun th = run_sequence(thornton.get(), fem, false, {v});
            ASSERT_FALSE(::testing::Test::HasFatalFailure());
            const double erb = rb.impacts[0].restitution, eth = th.impacts[0].restitution;
            SCOPED_TRACE(std::string(file) + " v = " + std::to_string(v));
            EXPECT_LE(std::fabs(rb.residual[0]), kEnergyBalanceTolerance);
            EXPECT_LE(std::fabs(th.residual[0]), kEnergyBalanceTolerance);
            std::string bracket = "-";
            if (v < v_yield) {  // elastic impact: nothing is dissipated
                EXPECT_NEAR(erb, 1.0, 1e-5);
                EXPECT_NEAR(eth, 1.0, 1e-5);
            } else if (k > 1) {  // the more plastic work, the lower e (strictly, past yield)
                EXPECT_LT(erb, previous_rb);
                EXPECT_LT(eth, previous_th);
            }
            // Between two FEM velocities the FEM e lies between their FEM e (e falls monotonically with v, as the
            // FEM points show); the law must stay in that bracket widened by the tolerance.
            for (size_t j = 1; j < fem_speeds.size(); ++j)
                if (v >= fem_speeds[j - 1] && v <= fem_speeds[j]) {
                    EXPECT_LT(fem_e[j], fem_e[j - 1]) << "the FEM's e falls with the impact velocity";
                    EXPECT_LE(erb, fem_e[j - 1] * (1 + ref.restitution_tolerance));
                    EXPECT_GE(erb, fem_e[j] * (1 - ref.restitution_tolerance));
                    char text[64];
                    std::snprintf(text, sizeof text, "[%.4f, %.4f]", fem_e[j], fem_e[j - 1]);
                    bracket = text;
                }
            std::printf("       %7.4f %7.2f   %.4f      %.4f     %8.2f    %8.2f    %s\n", v, v / v_yield, erb, eth,
                        rb.impacts[0].max_overlap / fem.delta_y, th.impacts[0].max_overlap / fem.delta_y,
                        bracket.c_str());
            previous_rb = erb;
            previous_th = eth;
        }
    }
}

// `epcontact restitution --law rathbone` (the CLI; library integrator epc_normal_impact, its own dt) agrees with this
// file's DEM, on the wall and for two identical spheres (--second-body sphere), at the FEM's 20 δ_y velocity.
void check_cli(const Reference& ref, const char* file) {
    if (std::string(EPC_CLI_PATH).empty()) GTEST_SKIP() << "built without the CLI (EPC_BUILD_CLI=OFF)";
    const FemCase fem = held_out_case(ref, file);
    ASSERT_FALSE(::testing::Test::HasFailure());
    const double mass = sphere_mass(fem);
    for (bool pair : {false, true}) {
        const Expected x = fem_expectations(fem, 1, 1, pair ? 2.0 : 1.0)[0];
        const double v = std::sqrt(2 * x.kinetic_in / (pair ? mass / 2 : mass));
        auto law = make_law(EPC_LAW_RATHBONE, fem, pair, ref.calibration);
        const ImpactRun run = run_sequence(law.get(), fem, pair, {v});
        ASSERT_FALSE(::testing::Test::HasFatalFailure());
        char command[1024];
        std::snprintf(command, sizeof command,
                      "'%s' restitution --law rathbone --youngs-modulus %.17g --poisson-ratio %.17g --yield-stress %.17g "
                      "--radius %.17g --density %.17g --velocities %.17g --parameter calibration=%g%s",
                      EPC_CLI_PATH, fem.E, fem.nu, fem.sigma_y, fem.R, kDensity, v, ref.calibration,
                      pair ? " --second-body sphere" : "");
        FILE* out = popen(command, "r");
        ASSERT_NE(out, nullptr) << command;
        char line[2][512] = {{0}, {0}};
        for (auto& l : line)
            if (!std::fgets(l, sizeof l, out)) l[0] = 0;
        ASSERT_EQ(pclose(out), 0) << command;
        ASSERT_EQ(std::string(line[0]), "impact_velocity_m_s,restitution,max_overlap_m,max_force_N,contact_time_s\n");
        double cv = 0, ce = 0, cdmax = 0, cfmax = 0, ctime = 0;
        ASSERT_EQ(std::sscanf(line[1], "%lf,%lf,%lf,%lf,%lf", &cv, &ce, &cdmax, &cfmax, &ctime), 5) << line[1];
        const ImpactRecord& r = run.impacts[0];
        std::printf("%s %s (%s): CLI e = %.6f, dmax = %.6g m, Fmax = %.6g N, t_c = %.4g s; this DEM e = %.6f, "
                    "dmax = %.6g m, Fmax = %.6g N, t_c = %.4g s\n",
                    file, pair ? "pair" : "wall", ref.label, ce, cdmax, cfmax, ctime, r.restitution, r.max_overlap,
                    r.max_force, r.contact_time);
        // Two velocity-Verlet integrations with different dt (t_H/2000 vs t_H/4000): O(dt²) apart.
        EXPECT_NEAR(ce, r.restitution, 1e-4);
        EXPECT_NEAR(cdmax, r.max_overlap, 1e-4 * r.max_overlap);
        EXPECT_NEAR(cfmax, r.max_force, 1e-4 * r.max_force);
        EXPECT_NEAR(ctime, r.contact_time, 2e-3 * r.contact_time);  // step-quantised contact time
    }
}

}  // namespace

// ---- fem_hemisphere (held out: r60_nu22, r150_nu35) against calibration 0 ----------------------------------------
TEST(DemFemReference, HemisphereHeldOutPathsAndReloadingEnergy) { check_fem_reference(kHemisphere); }

TEST(DemIdenticalSpheres, HemispherePairLawIsTheHalfProblem) { check_pair_law(kHemisphere); }

// Two identical spheres colliding twice: the first impact reaches the FEM's 20 δ_y maximum, the second re-loads the
// deformed contact and reaches its 50 δ_y maximum. (The FEM path went through a 5 δ_y cycle and a partial unloading
// at 20 δ_y before; its envelope is path-independent and a partial cycle is retraced, calibration README, so its
// 20 → 50 δ_y unloadings are those of a first impact to 20 δ_y.)
TEST(DemRepeatedImpacts, HemisphereTwoImpacts20Then50DeltaY) {
    for (const char* file : kHemisphere.held_out) check_repeated_impacts(kHemisphere, file, 1, 2);
}

// The whole FEM path as successive impacts on one contact: 5, 20, 50, 69.5 δ_y (r60_nu22) and 5, 20, 50, 100, 150,
// 422 δ_y (r150_nu35; the last beyond the fitted range).
TEST(DemRepeatedImpacts, HemisphereWholeFemPath) {
    for (const char* file : kHemisphere.held_out) check_repeated_impacts(kHemisphere, file, 0, -1);
}

TEST(DemWallRestitution, HemisphereAgainstFemAndThornton) { check_wall_restitution(kHemisphere); }

TEST(DemWallRestitution, HemisphereCliAgreesWithThisIntegration) { check_cli(kHemisphere, "r60_nu22.csv"); }

// ---- fem_data (held out: r200_nu30, r300_nu25) against calibration 1, the constants fitted to it ------------------
TEST(DemFemReference, HeldOutPathsAndReloadingEnergy) { check_fem_reference(kFemData); }

TEST(DemIdenticalSpheres, PairLawIsTheHalfProblem) { check_pair_law(kFemData); }

TEST(DemRepeatedImpacts, TwoImpacts20Then50DeltaY) {
    for (const char* file : kFemData.held_out) check_repeated_impacts(kFemData, file, 1, 2);
}

// The whole FEM path as four successive impacts on one contact: 5, 20, 50, 100 δ_y.
TEST(DemRepeatedImpacts, FourImpactsAlongTheFemPath) {
    for (const char* file : kFemData.held_out) check_repeated_impacts(kFemData, file, 0, 3);
}

TEST(DemWallRestitution, AgainstFemAndThornton) { check_wall_restitution(kFemData); }

TEST(DemWallRestitution, CliAgreesWithThisIntegration) { check_cli(kFemData, "r200_nu30.csv"); }
