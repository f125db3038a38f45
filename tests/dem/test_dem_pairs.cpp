// DEM check of the laws' pair mapping: two deformable spheres colliding head-on, integrated through the public C ABI
// (the two-body velocity-Verlet DEM of dem_support.hpp, a fresh epc_contact per impact), against the CalculiX FEM of
// the same pair (core/calibration/fem_pairs: every CSV present is checked). The law is created as a DEM code creates
// it for that pair: both materials, the second body a sphere, R* = R1 R2/(R1 + R2); the masses come from the radii
// and one density, m* = m1 m2/(m1 + m2).
//
// Reference (independent of the code under test), the quasi-static energy balance of the FEM pair curve
// (test_dem_impacts.cpp derives it for the sphere on a flat; for a pair the FEM's δ is already the change of the
// centre distance and its F the contact force, so the relative motion m* δ̈ = −F(δ) is the one-body problem in δ):
// an impact whose maximum overlap is the FEM cycle maximum δ_m has ½ m* v² = W(δ_m) = ∫_0^{δ_m} F_virgin dδ, and
// rebounds with e = √(W_unl/W(δ_m)), W_unl the work the FEM unloading branch from δ_m returns (trapezoid on the FEM
// points, good to ≈ 0.15 %, see test_dem_impacts.cpp). The DEM run at that v must reach δ_m and rebound with e.
//
// What the test asserts, per pair (kPairBounds), from the law's static errors on the same pair (bench/pair_errors.py,
// core/calibration/README.md "Pairs"; a force error f at a given energy moves δ_max by ≈ f/(1 + n), n ≈ 1.2–1.5, and
// e² = W_unl/W_in, where a loading error mostly cancels and the unloading error (shape s of F_max on a branch
// enclosing ≈ 0.43 F_m u_m, residual overlap dρ times ρ/(1 − ρ)) remains, test_dem_impacts.cpp):
//  * same_r1_e300 (two identical spheres, E/σ_y 300): rathbone's static errors on the pair are those on the flat
//    (RathbonePairs test): loading 2.63 % raw, unloading 2.60 % of F_max, residual 0.48 % at ρ ≈ 0.78. So δ_max
//    within 1.5 % (2.63 %/2.2 = 1.2 % expected) and e within 3 %, the target (shape 2.6 %/0.43 → 3 % in e, residual
//    0.48 % × 3.5 → 0.85 % in e). Measured: e −0.51 … +0.60 %, δ_max −0.11 … +0.43 %.
//  * the hard-on-soft pairs (an elastic sphere 20× stiffer on a soft one): hard_on_soft_r1 and hard_on_soft_r4
//    (E/σ_y 100, equal radii and the soft sphere 4× larger; the fit cases of rathbone's pair rule) and
//    hard_on_soft_r2_e300 (E/σ_y 300, the soft sphere 2× larger; held out). With the pair rule rathbone's static
//    errors are loading 3.5–3.8 %, unloading 3.0–3.4 % of F_max, residual 1.0–1.4 % (RathbonePairs tests): δ_max
//    within 1.5 % (3.8 %/2.2 = 1.7 % at worst, less where the loading error is below its maximum) and e within 3 %,
//    the target (shape 3.4 %/0.43 would allow more, but the unloading error sits near δ_m, where it is a small part of
//    the recovered work). Measured, 5 … 150 δ_y: e −0.06 … −2.59 % (r1), −2.81 … +0.14 % (r4), −2.15 … −0.05 %
//    (r2_e300, held out); δ_max within 0.8, 1.1, 0.7 %. The plain mapping (pair_rule = 1) gave e −13.6 % on r1 at
//    150 δ_y.
//  * same_r4_e300 (one material, E/σ_y 300, R1/R2 = 4): R* alone maps it (ι = 0, no pair rule); static errors
//    loading 0.94 %, unloading 2.90 % of F_max, residual 0.83 % (bench/pair_errors.py): δ_max within 1.5 % and e
//    within 3 %, as for same_r1_e300. Measured: e −0.29 … +2.24 % (largest at 150 δ_y), δ_max −0.20 … +0.23 %.
//  * a pair not listed: printed only, until its static errors are measured.
// For every impact, whatever the law's accuracy: the DEM's energy balance against the law's own quasi-static curve
// (1e-5 of the impact energy), equal and opposite forces (momentum 1e-12 of m* v), the relative motion depending
// on m* alone (the same impact with the masses split 4 m* / (4/3) m*: δ_max and e within 1e-9), and Thornton's law,
// which integrates in closed form with the pair's E*, p_y, R* (δ_max and e to 1e-4).
// Sanity check of the procedure: the same code on a sphere on a rigid flat (core/calibration/fem_hemisphere's
// held-out r60_nu22 and r150_nu35, body 2 a wall) gives the agreement of the existing DEM validation (its tolerances,
// test_dem_impacts.cpp; the same δ_max and e errors as its DemWallRestitution table, to the printed digit), and on two identical spheres it gives the FEM restitution of their sphere on a flat
// (r300_nu30, the same material: the symmetric half problem).
// Unequal radii and materials are checked elastically against Hertz's closed form (UnequalElasticSpheres...) until a
// pair FEM of unequal radii is present.
// Run time: a few seconds (≈ 4000 steps per Hertz time, dt = t_Hertz/4000 at each impact's speed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "dem_support.hpp"

#ifndef EPC_FEM_PAIRS_DIR
#error "EPC_FEM_PAIRS_DIR must name core/calibration/fem_pairs"
#endif
#ifndef EPC_FEM_HEMISPHERE_DIR
#error "EPC_FEM_HEMISPHERE_DIR must name core/calibration/fem_hemisphere"
#endif

using namespace dem;

namespace {

constexpr double kDensity = 7850.0;  // kg/m³, both spheres; only sets the velocity scale (½ m* v² = W)
// As test_dem_impacts.cpp: velocity Verlet at t_H/4000 conserves the energy to ≈ 6e-7 of the impact energy.
constexpr double kEnergyBalanceTolerance = 1e-5;
constexpr int kPathSteps = 200000;
constexpr double kStepsPerHertzTime = 4000.0;
constexpr double kNominalSlack = 0.06;  // the FEM maxima are nominal to a few % (test_dem_impacts.cpp)

// Bounds of one pair, derived in the header comment. assert_up_to: the largest nominal maximum (δ_m/δ_y) asserted.
struct PairBound {
    const char* tag;
    double assert_up_to, delta_max_tolerance, restitution_tolerance;
};
const PairBound kPairBounds[] = {
    {"same_r1_e300", 150.0, 0.015, 0.03},
    {"same_r4_e300", 150.0, 0.015, 0.03},
    {"hard_on_soft_r1", 150.0, 0.015, 0.03},
    {"hard_on_soft_r4", 150.0, 0.015, 0.03},
    {"hard_on_soft_r2_e300", 150.0, 0.015, 0.03},
};

const PairBound* bound_of(const std::string& tag) {
    for (const PairBound& b : kPairBounds)
        if (tag == b.tag) return &b;
    return nullptr;
}

double sphere_mass(double radius) { return kDensity * 4.0 / 3.0 * M_PI * radius * radius * radius; }
double relative_error(double value, double reference) { return value / reference - 1.0; }

// One head-on impact at `speed` on a fresh contact: body 1 (radius r1, mass m1) against body 2 (r2, m2), or against a
// rigid wall when m2 = 0.
struct HeadOn {
    double max_overlap = 0, restitution = 0;
    double residual = 0;  // (KE_in − KE_out − D_law)/KE_in, D_law the law's own quasi-static loop to the DEM's δ_max
    double momentum = 0;  // |Σ m v| after the impact / (m* v)
};

HeadOn head_on(const epc_law* law, double r1, double m1, double r2, double m2, double speed) {
    double radius_star = r1;
    if (m2 > 0) {
        EXPECT_EQ(epc_effective_radius(r1, r2, &radius_star), EPC_OK);
    }
    const double inverse2 = m2 > 0 ? 1.0 / m2 : 0.0;
    const double mass_star = 1.0 / (1.0 / m1 + inverse2);
    const epc_law_scales sc = law_scales(law, radius_star);
    const double dt = hertz_contact_time(mass_star, radius_star, sc.effective_modulus, speed) / kStepsPerHertzTime;
    ContactPtr contact = make_contact(law, radius_star);
    const double gap = 0.01 * sc.yield_overlap;  // start just out of contact
    const Body b1{-r1 - gap, 0.0, r1, 1.0 / m1};
    const Body b2 = m2 > 0 ? Body{r2, 0.0, r2, inverse2} : Body{0.0, 0.0, 0.0, 0.0};
    Dem sim(contact.get(), b1, b2, dt);
    sim.set_approach(speed);
    const ImpactRecord r = sim.impact();
    HeadOn h;
    h.max_overlap = r.max_overlap;
    h.restitution = r.restitution;
    h.momentum = m2 > 0 ? std::fabs(sim.momentum()) / (mass_star * speed) : 0.0;
    ContactPtr quasi = make_contact(law, radius_star);
    const double dissipated = path_work(quasi.get(), 0.0, r.max_overlap, kPathSteps) +
                              path_work(quasi.get(), r.max_overlap, 0.0, kPathSteps);
    h.residual = (r.kinetic_in - r.kinetic_out - dissipated) / r.kinetic_in;
    return h;
}

// One FEM maximum and what the DEM with the law made of it.
struct Row {
    double x_fem = 0;  // δ_m/δ_y, the pair's δ_y
    double nominal = 0;
    Expected fem{};
    double speed = 0;
    HeadOn law;
    double delta_max_error = 0, restitution_error = 0;
};

// The FEM maxima of `fem` as fresh impacts. A pair: the two spheres of the header, masses from their radii; a sphere on
// a flat (fem.pair false): the sphere against a wall.
std::vector<Row> impacts_at_fem_maxima(const FemCase& fem, const epc_law* law, const epc_law* thornton) {
    const double r1 = fem.pair ? fem.R1 : fem.R, r2 = fem.pair ? fem.R2 : 0.0;
    const double m1 = sphere_mass(r1), m2 = fem.pair ? sphere_mass(r2) : 0.0;
    double mass_star = m1;
    if (fem.pair) {
        EXPECT_EQ(epc_effective_mass(m1, m2, &mass_star), EPC_OK);
    }
    std::vector<Row> rows;
    for (int k = 0; k < static_cast<int>(fem.unloadings.size()); ++k) {
        Row row;
        row.fem = fem_expectations(fem, k, k, 1.0)[0];
        row.x_fem = row.fem.max_overlap / fem.delta_y;
        row.nominal = k < static_cast<int>(fem.nominal_maxima.size()) ? fem.nominal_maxima[k] : row.x_fem;
        row.speed = std::sqrt(2 * row.fem.kinetic_in / mass_star);
        row.law = head_on(law, r1, m1, r2, m2, row.speed);
        row.delta_max_error = relative_error(row.law.max_overlap, row.fem.max_overlap);
        row.restitution_error = relative_error(row.law.restitution, row.fem.restitution);
        SCOPED_TRACE(fem.file + " maximum " + std::to_string(k));
        EXPECT_LE(std::fabs(row.law.residual), kEnergyBalanceTolerance);
        EXPECT_LE(row.law.momentum, 1e-12);
        if (fem.pair) {
            // The relative motion depends on m* alone: split the same m* as 4 m* and (4/3) m*.
            const HeadOn split = head_on(law, r1, 4 * mass_star, r2, 4.0 / 3.0 * mass_star, row.speed);
            EXPECT_NEAR(split.max_overlap, row.law.max_overlap, 1e-9 * row.law.max_overlap);
            EXPECT_NEAR(split.restitution, row.law.restitution, 1e-9);
            EXPECT_LE(split.momentum, 1e-12);
        }
        // Thornton integrates in closed form with the pair's E*, p_y and R*: a check of the integrator.
        const HeadOn th = head_on(thornton, r1, m1, r2, m2, row.speed);
        const epc_law_scales s = law_scales(thornton, fem.R);
        const Expected closed = ThorntonClosedForm{s.effective_modulus, s.yield_pressure, fem.R, s.yield_overlap,
                                                   s.yield_force}.impacts({row.fem.kinetic_in})[0];
        EXPECT_NEAR(th.max_overlap, closed.max_overlap, 1e-4 * closed.max_overlap);
        EXPECT_NEAR(th.restitution, closed.restitution, 1e-4);
        EXPECT_LE(std::fabs(th.residual), kEnergyBalanceTolerance);
        rows.push_back(row);
    }
    return rows;
}

// The table of the report, and one machine-readable line per impact:
// pair_dem_row,<file>,<δ_m/δ_y>,<FEM e>,<law e>,<e error>,<FEM δ_m>,<DEM δ_max>,<δ_max error>,<asserted>
void print_rows(const FemCase& fem, const char* law_name, const std::vector<Row>& rows, double assert_up_to) {
    std::printf("\n%s: %s, %s (R1 = %g m, R2 = %g m, R* = %g m, delta_y = %.4g m)\n", fem.file.c_str(), law_name,
                fem.pair ? "two spheres head-on" : "sphere on a rigid wall", fem.pair ? fem.R1 : fem.R,
                fem.pair ? fem.R2 : 0.0, fem.R, fem.delta_y);
    std::printf("dm/dy    v[m/s]  | FEM e    law e    (err)    | FEM dm [m]    DEM dmax [m]  (err)    | energy res.\n");
    for (const Row& r : rows) {
        const bool asserted = r.nominal <= assert_up_to * (1 + 1e-9);
        std::printf("%7.2f %8.4f  | %.4f   %.4f  (%+6.2f%%) | %.6e  %.6e  (%+6.2f%%) | %+.1e%s\n", r.x_fem, r.speed,
                    r.fem.restitution, r.law.restitution, 100 * r.restitution_error, r.fem.max_overlap,
                    r.law.max_overlap, 100 * r.delta_max_error, r.law.residual, asserted ? "" : "  (printed only)");
        std::printf("pair_dem_row,%s,%.6g,%.6f,%.6f,%.6e,%.6e,%.6e,%.6e,%d\n", fem.file.c_str(), r.x_fem,
                    r.fem.restitution, r.law.restitution, r.restitution_error, r.fem.max_overlap, r.law.max_overlap,
                    r.delta_max_error, asserted ? 1 : 0);
    }
}

std::vector<std::string> pair_files() {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(EPC_FEM_PAIRS_DIR))
        if (entry.path().extension() == ".csv") files.push_back(entry.path().filename().string());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

// Every pair CSV present: rathbone created for the pair against the FEM pair's energy balance.
TEST(DemPairs, HeadOnImpactsAgainstEveryPairFem) {
    const std::vector<std::string> files = pair_files();
    ASSERT_GE(files.size(), 2u) << "core/calibration/fem_pairs holds at least same_r1_e300 and hard_on_soft_r1";
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        const FemCase fem = read_fem_case(EPC_FEM_PAIRS_DIR, file);
        ASSERT_TRUE(fem.pair) << file << ": header kind is not pair";
        ASSERT_EQ(fem.unloadings.size(), fem.nominal_maxima.size()) << file << ": one full unloading per maximum";
        auto law = make_pair_law(EPC_LAW_RATHBONE, fem), thornton = make_pair_law(EPC_LAW_THORNTON, fem);
        // The law's δ_y is the FEM header's (both from the pair's E*, R* and the smaller A_y σ_y).
        EXPECT_NEAR(law_scales(law.get(), fem.R).yield_overlap, fem.delta_y, 1e-9 * fem.delta_y);
        const std::vector<Row> rows = impacts_at_fem_maxima(fem, law.get(), thornton.get());
        const std::string tag = fem.header.count("tag") ? fem.header.at("tag") : file.substr(0, file.size() - 4);
        const PairBound* b = bound_of(tag);
        print_rows(fem, "rathbone", rows, b ? b->assert_up_to : -1.0);
        if (!b) {
            std::printf("%s: no bound for this pair yet (its static errors are not measured): printed only\n",
                        file.c_str());
            continue;
        }
        for (const Row& r : rows) {
            if (r.nominal > b->assert_up_to * (1 + 1e-9)) continue;
            SCOPED_TRACE("maximum " + std::to_string(r.nominal) + " delta_y");
            EXPECT_NEAR(r.x_fem, r.nominal, kNominalSlack * r.nominal);
            EXPECT_LE(std::fabs(r.delta_max_error), b->delta_max_tolerance);
            EXPECT_LE(std::fabs(r.restitution_error), b->restitution_tolerance);
        }
    }
}

// The same procedure on a sphere on a rigid flat (the held-out cases of the existing DEM validation, against
// calibration 0) gives that validation's agreement: δ_max within 2.5 %, e within 4 % up to the fitted range
// (203 δ_y), 5 % and 40 % beyond it (test_dem_impacts.cpp, kHemisphere).
TEST(DemPairs, SameProcedureOnASphereOnAFlat) {
    for (const char* file : {"r60_nu22.csv", "r150_nu35.csv"}) {
        SCOPED_TRACE(file);
        const FemCase fem = read_fem_case(EPC_FEM_HEMISPHERE_DIR, file);
        ASSERT_FALSE(fem.pair);
        ASSERT_GE(fem.unloadings.size(), 4u);
        auto law = make_law(EPC_LAW_RATHBONE, fem, false, 0.0), thornton = make_law(EPC_LAW_THORNTON, fem, false, 0.0);
        const std::vector<Row> rows = impacts_at_fem_maxima(fem, law.get(), thornton.get());
        print_rows(fem, "rathbone", rows, 1e300);
        for (const Row& r : rows) {
            const bool fitted = r.x_fem <= 203.0 * (1 + kNominalSlack);
            EXPECT_LE(std::fabs(r.delta_max_error), fitted ? 0.025 : 0.05) << r.x_fem;
            EXPECT_LE(std::fabs(r.restitution_error), fitted ? 0.04 : 0.40) << r.x_fem;
        }
    }
}

// Two identical spheres are each a sphere on a rigid flat at half the overlap (the symmetric half problem): the FEM
// restitution of same_r1_e300 at each maximum is that of r300_nu30 (fem_hemisphere, the same material) at the same
// δ_m/δ_y in each problem's own δ_y. verification.md puts the two FEMs within 0.13 % in force and 0.05 % of F_max in
// shape; their maxima land 0.5–3 % apart (the increments), where e changes by less than 0.3 %: 0.5 % covers both.
// The law's mapping is exact for this pair, so its e error is the same on both, to within that FEM difference.
TEST(DemPairs, IdenticalSpheresRestituteAsTheirSphereOnAFlat) {
    const FemCase pair = read_fem_case(EPC_FEM_PAIRS_DIR, "same_r1_e300.csv");
    const FemCase flat = read_fem_case(EPC_FEM_HEMISPHERE_DIR, "r300_nu30.csv");
    ASSERT_TRUE(pair.pair);
    ASSERT_EQ(pair.unloadings.size(), flat.unloadings.size());
    auto pair_law = make_pair_law(EPC_LAW_RATHBONE, pair), pair_thornton = make_pair_law(EPC_LAW_THORNTON, pair);
    auto flat_law = make_law(EPC_LAW_RATHBONE, flat, false, 0.0);
    auto flat_thornton = make_law(EPC_LAW_THORNTON, flat, false, 0.0);
    const std::vector<Row> p = impacts_at_fem_maxima(pair, pair_law.get(), pair_thornton.get());
    const std::vector<Row> f = impacts_at_fem_maxima(flat, flat_law.get(), flat_thornton.get());
    std::printf("\nsame_r1_e300 against r300_nu30: dm/dy pair, flat | FEM e pair, flat | law e error pair, flat\n");
    for (size_t k = 0; k < p.size(); ++k) {
        std::printf("  %7.2f %7.2f | %.4f %.4f (%+.2f%%) | %+.2f%% %+.2f%%\n", p[k].x_fem, f[k].x_fem,
                    p[k].fem.restitution, f[k].fem.restitution,
                    100 * relative_error(p[k].fem.restitution, f[k].fem.restitution), 100 * p[k].restitution_error,
                    100 * f[k].restitution_error);
        SCOPED_TRACE("maximum " + std::to_string(k));
        EXPECT_NEAR(p[k].fem.restitution, f[k].fem.restitution, 0.005 * f[k].fem.restitution);
        EXPECT_NEAR(p[k].restitution_error, f[k].restitution_error, 0.005);
    }
}

// Unequal radii and dissimilar materials, elastic: two spheres (R 1 mm and 4 mm, E 200 GPa / ν 0.3 and 70 GPa /
// ν 0.25, masses from the radii) with hertz created for the pair must reach Hertz's maximum overlap
// δ_max = (15 m* v²/(16 E* √R*))^{2/5} (Johnson 1985, ½ m* v² = (8/15) E* √R* δ_max^{5/2}) and rebound with e = 1:
// R* = R1 R2/(R1 + R2) = 0.8 mm, 1/E* = 0.91/200e9 + 0.9375/70e9 by hand, m* from both masses.
TEST(DemPairs, UnequalElasticSpheresReachTheHertzMaximum) {
    const double r1 = 1e-3, r2 = 4e-3, speed = 0.5;
    const double e_star = 1.0 / (0.91 / 200e9 + 0.9375 / 70e9), r_star = 0.8e-3;
    const double m1 = sphere_mass(r1), m2 = sphere_mass(r2), m_star = m1 * m2 / (m1 + m2);
    epc_law_config cfg;
    ASSERT_EQ(epc_law_config_init(&cfg), EPC_OK);
    cfg.law = EPC_LAW_HERTZ;
    cfg.second_body = EPC_BODY_SPHERE;
    cfg.material1 = epc_material{200e9, 0.3, 1e9};
    cfg.material2 = epc_material{70e9, 0.25, 0.3e9};
    epc_law* raw = nullptr;
    ASSERT_EQ(epc_law_create(&cfg, &raw), EPC_OK) << epc_last_error();
    LawPtr law(raw);
    const HeadOn h = head_on(law.get(), r1, m1, r2, m2, speed);
    const double expected = std::pow(15 * m_star * speed * speed / (16 * e_star * std::sqrt(r_star)), 0.4);
    std::printf("unequal elastic pair: delta_max %.9e m (Hertz %.9e m), e = %.9f\n", h.max_overlap, expected,
                h.restitution);
    // Velocity Verlet at t_H/4000: the sampled turning point is within O((ω dt)²) of the maximum (measured 1.7e-8).
    EXPECT_NEAR(h.max_overlap, expected, 1e-6 * expected);
    EXPECT_NEAR(h.restitution, 1.0, 1e-6);
    EXPECT_LE(std::fabs(h.residual), kEnergyBalanceTolerance);
    EXPECT_LE(h.momentum, 1e-12);
}
