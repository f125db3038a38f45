// Support for the DEM validation tests (tests/dem): the held-out CalculiX FEM curves of core/calibration/fem_hemisphere
// (whole hemisphere, finite strain, δ = approach of the centre) and core/calibration/fem_data (truncated region, small
// strain) turned into quasi-static impact energies, a two-body velocity-Verlet DEM driven through the public C ABI only
// (epc_contact_update on one handle that lives across impacts), and the quasi-static work of a law along an overlap
// path. Nothing here includes core/: the references are the FEM data, the energy balance, and closed forms written
// from docs/physics.md (Thornton, Hertz).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "epcontact/epcontact.h"
#include "fem_csv.hpp"

namespace dem {

// ---- FEM data ---------------------------------------------------------------------------------------------------
struct Point {
    double overlap, force;
};

using FemPoint = epc_test::FemPoint;

// One FULL unloading of the FEM path (the force reaches zero), from a maximum on the virgin curve.
struct FemUnloading {
    int cycle = 0;
    double max_overlap = 0, max_force = 0;  // the turning point (last virgin point before the unloading)
    std::vector<Point> branch;              // from the maximum down to the first point with zero force
    std::vector<Point> reloading;           // the re-loading of the same cycle, from zero force up to the maximum
    double residual = 0;                    // zero crossing of the force (last two loaded points extrapolated)
};

// A sphere on a rigid flat (the FEM problem), or two deformable spheres (core/calibration/fem_pairs, header kind
// "pair": both materials, both radii, δ the change of the centre distance, F the contact force).
struct FemCase {
    std::string file;
    std::map<std::string, std::string> header;
    double E = 0, nu = 0, sigma_y = 0, R = 0, delta_y = 0, F_y = 0;  // a pair: sphere 1's material, R = the pair's R*
    bool pair = false;
    // A pair's spheres; an elastic sphere gets σ_y = E, so that the other yields first (the laws' rule:
    // yielding_body.hpp), as bench/fem_cases.py does.
    epc_material material1{}, material2{};
    double R1 = 0, R2 = 0;
    std::vector<Point> virgin;             // the virgin (envelope) curve from (0, 0), strictly increasing overlap
    std::vector<FemUnloading> unloadings;  // full unloadings in path order (the header's maxima_delta_over_delta_y)
    std::vector<double> nominal_maxima;    // that header list, in δ_y
    std::vector<FemPoint> points;

    // Work of the virgin curve from 0 to δ (trapezoid on the FEM points, linear between them).
    double load_work(double overlap) const;
    // Work of the virgin curve between two overlaps.
    double load_work(double from, double to) const { return load_work(to) - load_work(from); }
    // Work returned by an unloading branch from its maximum to zero force (trapezoid).
    static double unload_work(const FemUnloading& u);
    // Work of a re-loading branch from zero force up to its maximum (trapezoid).
    static double reload_work(const FemUnloading& u);
};

// `folder` is EPC_FEM_HEMISPHERE_DIR or EPC_FEM_DATA_DIR.
FemCase read_fem_case(const std::string& folder, const std::string& file);

// FEM-derived expectation of one impact of a sequence (quasi-static energy balance, see the test file).
struct Expected {
    double kinetic_in;   // J, ½ m* v² of the impact
    double max_overlap;  // m
    double restitution;
};
// Successive impacts of a sphere on a rigid flat, reaching the FEM maxima unloadings[first .. last] in turn (the
// FEM path loads to each maximum, unloads fully, re-loads along the unloading branch and on up the virgin curve:
// exactly what repeated impacts on one contact do). `scale` = 1 for a sphere on a flat, 2 for two identical spheres
// (total overlap 2δ and contact work 2W at the same force, see the test file).
std::vector<Expected> fem_expectations(const FemCase& fem, int first, int last, double scale);

// ---- laws and handles -------------------------------------------------------------------------------------------
struct LawDeleter {
    void operator()(epc_law* law) const { epc_law_destroy(&law); }
};
struct ContactDeleter {
    void operator()(epc_contact* c) const { epc_contact_destroy(&c); }
};
using LawPtr = std::unique_ptr<epc_law, LawDeleter>;
using ContactPtr = std::unique_ptr<epc_contact, ContactDeleter>;

// The FEM material against a rigid flat (pair = false) or against an identical sphere (pair = true); `calibration`
// is the law parameter of rathbone and fem_table (0 = the newest, fitted to fem_hemisphere; 1 = that of 0.1.0,
// fitted to fem_data) and is not passed to other laws.
LawPtr make_law(int32_t law, const FemCase& fem, bool pair, double calibration);
// A pair case's law as a DEM code creates it: both materials, the second body a sphere, default parameters.
LawPtr make_pair_law(int32_t law, const FemCase& pair);
ContactPtr make_contact(const epc_law* law, double effective_radius);
epc_law_scales law_scales(const epc_law* law, double effective_radius);
double update(epc_contact* c, double overlap);

// Quasi-static work ∫F dδ along the straight segment from→to on `contact` (its state advances), trapezoid with n
// equal sub-steps; negative when unloading.
double path_work(epc_contact* contact, double from, double to, int n);

// ---- the DEM ----------------------------------------------------------------------------------------------------
// Two bodies on the line of centres (x), body 2 to the right of body 1. A rigid wall is body 2 with radius 0 and
// inverse mass 0. Overlap δ = r1 + r2 − (x2 − x1); the contact force F pushes body 1 to −x and body 2 to +x.
struct Body {
    double x, v, radius, inverse_mass;
};

struct ImpactRecord {
    double kinetic_in = 0, kinetic_out = 0;  // relative kinetic energy ½ m* v_rel² before / after, J
    double restitution = 0;                  // v_rel,out / v_rel,in
    double max_overlap = 0, max_force = 0;
    double contact_time = 0;  // from the first to the last step with a force
    int64_t steps = 0;        // steps with a force
    std::vector<Point> approach, recession;  // (δ, F) samples with a force, approaching / receding
};

class Dem {
public:
    Dem(epc_contact* contact, Body b1, Body b2, double time_step);
    double overlap() const { return b1_.radius + b2_.radius - (b2_.x - b1_.x); }
    double approach_velocity() const { return b1_.v - b2_.v; }  // dδ/dt
    double effective_mass() const { return 1.0 / (b1_.inverse_mass + b2_.inverse_mass); }
    double relative_kinetic() const;
    // Momentum of the finite-mass bodies (conserved when neither is a wall).
    double momentum() const;
    // Sets the velocities so that the bodies approach at `speed` with the centre of mass at rest (a wall stays put).
    void set_approach(double speed);
    // Integrates one impact: until the bodies have touched, the force has fallen back to zero and they separate.
    ImpactRecord impact(int64_t max_steps = 50000000);
    // Integrates force-free flight until the overlap is below −gap (bodies moving apart).
    void fly_apart(double gap, int64_t max_steps = 50000000);
    double time_step() const { return dt_; }

private:
    void step();
    epc_contact* contact_;
    Body b1_, b2_;
    double dt_, force_ = 0;
};

// Hertz contact duration 2.868 (m*² / (R* E*² v))^{1/5} (Johnson 1985).
double hertz_contact_time(double effective_mass, double effective_radius, double effective_modulus, double speed);

// ---- Thornton (1997) in closed form, from docs/physics.md ("thornton"; Rathbone et al. 2015 Eqs. 1–3) --
// Given the kinetic energy of each successive impact on one contact: the maximum overlap and restitution.
struct ThorntonClosedForm {
    double E_star, p_y, R_star, delta_y, F_y;
    double load_force(double overlap) const;
    // Impact k reaches δ_m,k with KE_k = W_unl(δ_m,k−1) + ∫_{δ_m,k−1}^{δ_m,k} F_virgin (first impact: from 0).
    std::vector<Expected> impacts(const std::vector<double>& kinetic) const;
};

}  // namespace dem
