// fem_table: the accurate-but-expensive reference law (docs/physics.md "fem_table"): it interpolates epcontact's OWN
// CalculiX FEM curves of an elastic–perfectly plastic sphere on a rigid flat directly, instead of a fitted closed
// form. Three tables, chosen by the law parameter `calibration` (0 = the newest = 3, the default):
//  * table 1 (calibration 1, the table of version 0.1.0, numbers unchanged): core/calibration/fem_data, the
//    truncated-region, small-strain FEM with a compliance-corrected overlap; held out r200_nu30, r300_nu25;
//  * table 2 (calibration 2): core/calibration/fem_hemisphere, the whole hemisphere with finite strain (NLGEOM),
//    δ = the approach of the sphere's centre (what a DEM code calls the overlap); held out r60_nu22, r150_nu35,
//    r500_nu30 (tests/laws/test_fem_table.cpp measures the error on them); built from ten grid cases, frozen;
//  * table 3 (calibration 3): table 2's method on every grid case of core/calibration/fem_hemisphere (fourteen:
//    the rows E/σ_y 30, 100, 300, 1000, 3000, each at ν 0.15, 0.3, 0.45 but r3000_nu15), the same held-out cases.
// All are generated structs calibration/fem_table_data_<n>.hpp, written by core/calibration/make_fem_table.py
// --number n (one command each, deterministic) from the FEM cases with role `fit` only. Method, fills and
// continuations of the tables: the generator's docstring and core/calibration/README.md.
//
// Normalised variables: x = δ/δ_y, f = F/F_y (δ_y, F_y of Rathbone et al. Eq. 2 with the pair's E*, R*, p_y),
// λ = ln(E'/σ_y), E' = E/(1−ν²), ν: of the body that yields first (yielding_body.hpp), as for rathbone (exact on a
// rigid flat and for two identical spheres, an interpolation for other pairs).
//
// Choices (ours, stated):
//  * Material: each table is a grid of cells E/σ_y × ν (table 1: {50, 100, 500, 1000, 2000} × {0.2, 0.3, 0.4};
//    table 2: the grid cases that exist, {30, 100, 300, 3000} × {0.15, 0.3, 0.45} today; cells without FEM are
//    filled from the ν-effect of the same row or of neighbouring rows, marked in the table). A law blends the cells
//    once, at creation, with non-negative weights: along each ν column linear in λ (table 1) or linear in
//    ε ∝ exp(−2λ), the flat problem's δ_y/R (table 2: with finite strain F/F_y at a given x also depends on δ/R =
//    ε x, and the FEM's departure from the hard-material limit grows about linearly in ε), then linear in ν. Outside
//    the grid λ and ν are clamped to its edges (the nearest tabulated material; no extrapolation in material). The
//    blended law keeps every monotonicity property of the cells. Memory: the blended curves live in the law's
//    Parameters (≈ 2.6 kB per law handle); the static tables ≈ 27 + 31 kB; per contact 3 doubles.
//  * Loading: x ≤ 1: Hertz, F = F_y x^{3/2}. 1 < x ≤ x_top (100 for table 1, 200 for table 2): cubic Hermite in x
//    on knots uniform in ln x (ratio ≤ 1.155), with the Fritsch–Carlson-limited slopes of the table (monotone, C¹; at
//    x = 1 value 1 and slope 1.5, so the curve joins Hertz with equal force and stiffness). x > x_top (beyond the
//    FEM): the tangent at x_top — smooth (C¹), monotone, linear like the fully plastic limit F ≈ 2πRδH. The interval
//    is found from ln x (one log per step).
//  * Finite-sphere factor (table 2): F = F_y f(x) (1 + K h(x)), K = κ(ν) √ε, h = √x below yield (so F/F_Hertz − 1 =
//    κ a/R: the FEM's centre approach is stiffer than Hertz by O(a/R), core/calibration/README.md) and 1.5 − 0.5/x
//    beyond (value and slope continuous at x = 1, bounded); the table's f is the FEM curve divided by the same
//    factor. √ε = √(δ_y/R*) E*/E' of the yielding body, at most that of the softest row. Table 1: K = 0.
//  * Turning point (δ_m, F_m), x_m > 1 (computed once, at the first step below a yielded maximum): residual ratio
//    ρ(x_m) linear in ln x_m between the knots x_m (table 1: {1, 5, 10, 20, 50, 100}; table 2: {1, 2, 5, 10, 20, 50,
//    100, 150, 200}; ρ(1) = 0); beyond the last knot: 1 − ρ = (1 − ρ_N)(x_m/x_N)^{−β}, β from ρ's slope in ln x_m
//    over the last interval (C¹, ρ < 1 always, so a branch always recovers something). δ_res = ρ δ_m; stored as the
//    elastic recovery u_m = δ_m − δ_res > 0.
//  * Unloading / re-loading below δ_m: F = F_m g(s), s = √r, r = 1 − (δ_m − δ)/u_m = (δ − δ_res)/u_m, g the
//    normalised FEM unloading shape tabulated at the x_m knots (13 knots uniform in s, cubic Hermite, monotone,
//    g(0) = 0, g(1) = 1: F = F_m at δ_m exactly, F = 0 at δ_res) and blended linearly in ln x_m between the two
//    knots around x_m (recomputed each step from δ_m: one log; beyond the last knot its shape). The x_m = 1 shape
//    is s³ = r^{3/2}, i.e. Hertz, exact for a cubic Hermite. Table 2 takes F = min(F_m g, F_virgin(δ)): near yield
//    the finite-sphere factor lifts F_m above the Hertz shape's continuation (by ≤ 0.33 % of F_m, the generator's
//    self-check), and a branch never rises above the virgin curve. Re-loading retraces the branch (the FEM does,
//    core/calibration/README.md) up to δ_m, then continues on the virgin curve (a new maximum). F = 0 for
//    δ ≤ δ_res; the state is kept while separated.
//  * Never yielded (δ_m ≤ δ_y): unloads and re-loads along the virgin curve itself.
//  * Contact radius: √(R* δ) on virgin loading; on unloading the elastic (Sneddon) dF/dδ = 2E* a, as rathbone.
//  * Cost per step: one log (interval / shape weights), two cubic Hermite evaluations on unloading (table 2: plus the
//    virgin curve for the min), one sqrt; no per-step iteration. That, and the memory above, is the price of the
//    reference.
// State (3 doubles; all zero = fresh; the same layout for both tables):
//   virgin mode    (slot 2 == 0): slot 0 = δ_m, slot 1 = F_m
//   unloading mode (slot 2 >  0): slot 0 = δ_m, slot 1 = F_m, slot 2 = u_m = δ_m − δ_res (0 < u_m ≤ δ_m)
// Range of the data: table 1 E/σ_y 50–2000, ν 0.2–0.4, δ ≤ 100 δ_y and δ/R ≤ 0.02; table 2 E/σ_y 30–3000, ν
// 0.15–0.45, δ ≤ 150–200 δ_y and δ/R ≤ 0.1 (E/σ_y = 30: to 17 δ_y; beyond a case's data the table continues it as
// make_fem_table.py says).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>

#include "epcontact/core/error.hpp"
#include "epcontact/core/stored_state.hpp"
#include "epcontact/core/law_setup.hpp"
#include "epcontact/core/laws/common/law_parameters.hpp"
#include "epcontact/core/material.hpp"
#include "epcontact/core/response.hpp"
#include "epcontact/core/laws/common/yielding_body.hpp"
#include "epcontact/core/calibration/fem_table_data_1.hpp"
#include "epcontact/core/calibration/fem_table_data_2.hpp"
#include "epcontact/core/calibration/fem_table_data_3.hpp"

namespace epcontact {

struct FemTable {
    static constexpr LawId id{9}; // EPC_LAW_FEM_TABLE
    static constexpr const char* name = "fem_table";
    static constexpr const char* source =
        "interpolation of epcontact's own CalculiX FEM curves (elastic-perfectly plastic sphere on a rigid flat, "
        "core/include/epcontact/core/calibration/fem_table_data_<n>.hpp from make_fem_table.py): monotone cubic Hermite in delta/delta_y, "
        "linear in the material (ln(E'/sigma_y) for table 1, delta_y/R for tables 2 and 3) and nu, FEM residual overlaps "
        "and unloading shapes";
    static constexpr bool closed_form = false;  // a table, not a formula (still no per-step iteration)
    static constexpr bool yields = true;
    static constexpr int state_size = 3;
    static constexpr std::array<const char*, 3> slot_names{"max_overlap_m", "max_force_N", "elastic_recovery_m_or_0"};
    static constexpr std::array<ParameterSpec, 1> parameter_specs{choice_parameter(
        "calibration",
        "FEM table: 0 the newest (= 3), 1 table 1 of version 0.1.0 (truncated-region, small-strain FEM), 2 table 2 "
        "(whole hemisphere, finite strain, centre approach; ten grid cases), 3 table 3 (the same FEM, every grid case)",
        4)};
    static constexpr int newest_calibration = 3;
    using State = std::array<double, state_size>;

    // The tables (calibration/fem_table_data_<n>.hpp); each law blends one of them, with its own dimensions.
    using Table1 = calibration::FemTableData1;
    using Table2 = calibration::FemTableData2;
    using Table3 = calibration::FemTableData3;
    static constexpr int max_nx = std::max({Table1::nx, Table2::nx, Table3::nx});
    static constexpr int max_nxm = std::max({Table1::nxm, Table2::nxm, Table3::nxm});
    static constexpr int max_ns = std::max({Table1::ns, Table2::ns, Table3::ns});
    // Tables 2 and 3 (the whole-hemisphere, finite-strain FEM) blend the materials in ε and carry the finite-sphere
    // factor; table 1 does neither.
    template <class T>
    static constexpr bool finite_sphere = !std::is_same_v<T, Table1>;
    // Calls f with the table the law's calibration selects (a value of its type: the tables are static data).
    template <class F>
    static decltype(auto) with_table(int calibration, F&& f) {
        switch (calibration) {
        case 1: return f(Table1{});
        case 2: return f(Table2{});
        default: return f(Table3{});
        }
    }

    struct Parameters {
        using law = FemTable;
        PairProperties pair;
        double yield_ratio;         // δ_y / R*
        double yield_force_factor;  // F_y / R*² = (4/3) E* (δ_y/R*)^{3/2}
        double root_yield_ratio;    // √(δ_y/R*)
        int calibration;            // the table: 1, 2 or 3
        double size_term;           // K of the finite-sphere factor 1 + K h(x) (tables 2, 3; 0 for table 1)
        double knots_per_log;       // (nx − 1)/ln x[nx − 1]: the knot interval of x is ⌊ln x · this⌋ (± 1); the
                                    // knots themselves come from the table type (update_with<T>)
        double log_xm_step[max_nxm];  // ln(xm[k + 1]/xm[k]): the unloading weight then costs one log per step, not two
        double f[max_nx], df[max_nx];  // blended F/F_y and d(F/F_y)/dx at the x knots
        double rho[max_nxm];           // blended δ_res/δ_m at the x_m knots
        double rho_beta;               // decay exponent of 1 − ρ beyond the last x_m knot
        double g[max_nxm][max_ns], dg[max_nxm][max_ns];  // blended unloading shapes and dg/ds
    };

    // Adds weight × cell of table T to p.
    template <class T>
    static void accumulate(Parameters& p, const typename T::Cell& c, double weight) {
        if (!(weight > 0.0)) return;
        for (int k = 0; k < T::nx; ++k) {
            p.f[k] += weight * c.f[k];
            p.df[k] += weight * c.df[k];
        }
        for (int k = 0; k < T::nxm; ++k) {
            p.rho[k] += weight * c.rho[k];
            for (int q = 0; q < T::ns; ++q) {
                p.g[k][q] += weight * c.g[k][q];
                p.dg[k][q] += weight * c.dg[k][q];
            }
        }
    }

    // Blends the cells of table T around the yielding body's (λ, ν) into p: along a ν column linear in λ
    // (in_eps false, table 1) or linear in ε ∝ exp(−2λ), the flat problem's δ_y/R (in_eps true, table 2).
    // Returns the weight of column j + 1 and j (the ν interval) through w_nu_out, j_out.
    template <class T, bool in_eps>
    static void blend(Parameters& p, double lambda, double poisson_ratio, int& j_out, double& w_nu_out) {
        p.knots_per_log = (T::nx - 1) / std::log(T::x[T::nx - 1]);
        for (int k = 0; k + 1 < T::nxm; ++k) p.log_xm_step[k] = std::log(T::xm[k + 1] / T::xm[k]);
        // ν column pair and weight (clamped to the grid).
        const double nu = std::clamp(poisson_ratio, T::nu[0], T::nu[T::cols - 1]);
        int j = 0;
        while (j < T::cols - 2 && nu >= T::nu[j + 1]) ++j;
        const double w_nu = (nu - T::nu[j]) / (T::nu[j + 1] - T::nu[j]);
        for (int column = j; column <= j + 1; ++column) {
            const double w_column = column == j ? 1.0 - w_nu : w_nu;
            const double shift = std::log(1.0 - T::nu[column] * T::nu[column]);  // λ = ln(E/σ_y) − ln(1−ν²)
            auto lambda_of = [&](int row) { return std::log(T::e_over_sigma_y[row]) - shift; };
            const double l = std::clamp(lambda, lambda_of(0), lambda_of(T::rows - 1));
            int i = 0;
            while (i < T::rows - 2 && l >= lambda_of(i + 1)) ++i;
            double w_lambda;
            if constexpr (in_eps) {
                const double e0 = std::exp(-2.0 * lambda_of(i)), e1 = std::exp(-2.0 * lambda_of(i + 1));
                w_lambda = std::clamp((std::exp(-2.0 * l) - e0) / (e1 - e0), 0.0, 1.0);
            } else {
                w_lambda = (l - lambda_of(i)) / (lambda_of(i + 1) - lambda_of(i));
            }
            accumulate<T>(p, T::cells[i][column], w_column * (1.0 - w_lambda));
            accumulate<T>(p, T::cells[i + 1][column], w_column * w_lambda);
        }
        j_out = j;
        w_nu_out = w_nu;
    }

    // Beyond the last x_m knot 1 − ρ decays as a power of x_m whose exponent continues the last knot interval.
    template <class T>
    static void set_residual_tail(Parameters& p) {
        constexpr int n = T::nxm;
        const double last = p.rho[n - 1], previous = p.rho[n - 2];
        p.rho_beta = std::max(0.0, (last - previous) / std::log(T::xm[n - 1] / T::xm[n - 2]) / (1.0 - last));
    }

    static Parameters make(const LawSetup& setup) {
        Parameters p{};
        p.pair = pair_properties(setup, yields);
        p.yield_ratio = yield_overlap_per_radius(p.pair.effective_modulus, p.pair.yield_pressure);
        p.yield_force_factor = yield_force_per_radius_squared(p.pair.effective_modulus, p.yield_ratio);
        p.root_yield_ratio = std::sqrt(p.yield_ratio);
        const YieldingBody body = yielding_body(setup);
        const double lambda = std::log(body.plane_strain_modulus / body.yield_stress);
        const int choice = static_cast<int>(read_parameter<FemTable>(setup, 0));
        p.calibration = choice == 0 ? newest_calibration : choice;
        p.size_term = 0.0;
        with_table(p.calibration, [&](auto table) {
            using T = decltype(table);
            int j;
            double w_nu;
            blend<T, finite_sphere<T>>(p, lambda, body.poisson_ratio, j, w_nu);
            if constexpr (finite_sphere<T>) p.size_term = finite_sphere_term<T>(p, body, lambda, j, w_nu);
            // Exact anchors (the blend of equal values may differ from them in the last bit).
            p.f[0] = 1.0;
            p.df[0] = 1.5;
            p.rho[0] = 0.0;
            set_residual_tail<T>(p);
        });
        return p;
    }

    // K of a finite-strain table's finite-sphere factor 1 + K h(x), for the ν column pair j, w_nu of the blend.
    template <class T>
    static double finite_sphere_term(const Parameters& p, const YieldingBody& body, double lambda, int j, double w_nu) {
        // K = κ(ν) √ε: κ linear in ν between the columns (clamped, the weights of the blend), √ε of the flat
        // problem of the yielding body, √(δ_y/R*) E*/E' (exact on a rigid flat and for identical spheres),
        // taken at the softest tabulated E/σ_y when the material is softer (no extrapolation in material).
        const double kappa = (1.0 - w_nu) * T::kappa[j] + w_nu * T::kappa[j + 1];
        const double nu = std::clamp(body.poisson_ratio, T::nu[0], T::nu[T::cols - 1]);
        const double lambda_soft = std::log(T::e_over_sigma_y[0] / (1.0 - nu * nu));
        const double root_eps = p.root_yield_ratio * p.pair.effective_modulus / body.plane_strain_modulus *
                                std::min(1.0, std::exp(lambda - lambda_soft));
        return kappa * root_eps;
    }

    // Cubic Hermite on [x0, x0 + h] with values y0, y1 and slopes m0, m1 at t = (x − x0)/h: value and d/dx.
    static void hermite(double t, double h, double y0, double y1, double m0, double m1, double& value, double& slope) {
        const double u = 1.0 - t;
        value = (1.0 + 2.0 * t) * u * u * y0 + t * u * u * h * m0 + t * t * (3.0 - 2.0 * t) * y1 + t * t * (t - 1.0) * h * m1;
        slope = 6.0 * t * (t - 1.0) * (y0 - y1) / h + u * (1.0 - 3.0 * t) * m0 + t * (3.0 * t - 2.0) * m1;
    }

    // Virgin curve F/F_y and its x-derivative at x = δ/δ_y, with the finite-sphere factor 1 + K h(x) of tables 2, 3:
    // h = √x below yield, 1.5 − 0.5/x beyond (value 1 and slope 1/2 at x = 1 on both sides: C¹).
    template <class T>
    static void virgin_shape(const Parameters& p, double x, double& f, double& dfdx) {
        table_shape<T>(p, x, f, dfdx);
        if constexpr (finite_sphere<T>) {  // table 1 has no finite-sphere factor
            double h, dh;
            if (x <= 1.0) {
                h = std::sqrt(x);
                dh = h > 0.0 ? 0.5 / h : 0.0;
            } else {
                const double inv = 1.0 / x;
                h = 1.5 - 0.5 * inv;
                dh = 0.5 * inv * inv;
            }
            const double factor = 1.0 + p.size_term * h;
            dfdx = dfdx * factor + f * p.size_term * dh;
            f *= factor;
        }
    }

    // The tabulated curve alone (Hertz below yield, the table, its tangent beyond).
    template <class T>
    static void table_shape(const Parameters& p, double x, double& f, double& dfdx) {
        constexpr int nx = T::nx;
        if (x <= 1.0) {
            const double s = std::sqrt(x);
            f = x * s;
            dfdx = 1.5 * s;
            return;
        }
        if (x >= T::x[nx - 1]) {  // tangent extrapolation beyond the FEM
            f = p.f[nx - 1] + p.df[nx - 1] * (x - T::x[nx - 1]);
            dfdx = p.df[nx - 1];
            return;
        }
        // Knots uniform in ln x: the interval from the log, corrected for rounding against the stored knots.
        int k = static_cast<int>(std::log(x) * p.knots_per_log);
        k = std::clamp(k, 0, nx - 2);
        if (x < T::x[k] && k > 0) --k;
        if (x >= T::x[k + 1] && k < nx - 2) ++k;
        const double h = T::x[k + 1] - T::x[k];
        hermite((x - T::x[k]) / h, h, p.f[k], p.f[k + 1], p.df[k], p.df[k + 1], f, dfdx);
    }

    template <class T>
    static NormalResponse loading(const Parameters& p, double radius, double overlap) {
        const double yield_overlap = p.yield_ratio * radius;
        const double yield_force = p.yield_force_factor * radius * radius;
        const double x = overlap / yield_overlap;
        double f, dfdx;
        virgin_shape<T>(p, x, f, dfdx);
        NormalResponse r;
        r.force = yield_force * f;
        r.stiffness = yield_force / yield_overlap * dfdx;
        r.contact_radius = radius * p.root_yield_ratio * std::sqrt(x);  // √(R* δ)
        r.branch = x > 1.0 ? Branch::plastic : Branch::elastic;
        return r;
    }

    // The x_m knot interval k and weight w (linear in ln x_m) of the unloading shape; beyond the last knot its shape.
    template <class T>
    static void shape_weights(const Parameters& p, double xm, int& k, double& w) {
        constexpr int nxm = T::nxm;
        if (xm >= T::xm[nxm - 1]) {
            k = nxm - 2;
            w = 1.0;
            return;
        }
        k = 0;
        while (k < nxm - 2 && xm >= T::xm[k + 1]) ++k;
        w = std::clamp(std::log(xm / T::xm[k]) / p.log_xm_step[k], 0.0, 1.0);
    }

    // δ_res/δ_m of a yielded maximum at x_m = δ_m/δ_y > 1.
    template <class T>
    static double residual_ratio(const Parameters& p, double xm) {
        constexpr int nxm = T::nxm;
        if (xm >= T::xm[nxm - 1]) return 1.0 - (1.0 - p.rho[nxm - 1]) * std::pow(xm / T::xm[nxm - 1], -p.rho_beta);
        int k;
        double w;
        shape_weights<T>(p, xm, k, w);
        return (1.0 - w) * p.rho[k] + w * p.rho[k + 1];
    }

    // All finite, all ≥ 0, the recovery no larger than the maximum overlap, and a force needs an overlap
    // (& rather than &&: branch-free for the batch's validation pass).
    // Bounded as stored_state.hpp says: δ_m <= R*, F_m below the stored-coefficient bound (the table's curve is not
    // proven below Hertz everywhere, so the Hertz bound of the closed-form laws is not used here).
    static bool state_valid(const Parameters&, double radius, const State& s) noexcept {
        const bool finite = stored_overlap_valid(s[0], radius) & stored_coefficient_valid(s[1]) & std::isfinite(s[2]);
        return finite & (s[2] >= 0.0) & (s[2] <= s[0]) & !((s[1] > 0.0) & (s[0] == 0.0));
    }
    static std::string state_message(const Parameters&, double radius, const State& s) {
        return std::string("(") + slot_names[0] + " = " + format_value(s[0]) + ", " + slot_names[1] + " = " +
               format_value(s[1]) + ", " + slot_names[2] + " = " + format_value(s[2]) + "): all finite and >= 0, " +
               slot_names[0] + " <= effective_radius = " + format_value(radius) + " m, " + slot_names[1] +
               " <= 1e200, " + slot_names[2] + " <= " + slot_names[0] + ", and a force needs an overlap";
    }

    // The update of one table: its knots are compile-time constants (as in 0.1.0, which had one table), so the
    // knot searches unroll and their bounds fold; the blended values come from p.
    template <class T>
    static NormalResponse update_with(const Parameters& p, double radius, double overlap, State& s) {
        if (!(overlap > 0.0)) return NormalResponse{};  // separated: the state (δ_m, F_m, u_m) is kept
        if (overlap >= s[0]) {  // virgin curve: a new maximum (also re-loading past δ_m, which ends unloading mode)
            const NormalResponse r = loading<T>(p, radius, overlap);
            s = State{overlap, r.force, 0.0};
            return r;
        }
        const double yield_overlap = p.yield_ratio * radius;
        if (s[2] == 0.0) {  // first step below the maximum
            // Below a maximum that never yielded the contact unloads along Hertz, i.e. the virgin curve itself.
            if (s[0] <= yield_overlap) return loading<T>(p, radius, overlap);
            const double recovery = (1.0 - residual_ratio<T>(p, s[0] / yield_overlap)) * s[0];
            if (!(recovery > 0.0)) return loading<T>(p, radius, overlap);  // δ_m underflowed: nothing to unload
            s[2] = recovery;
        }
        const double r = 1.0 - (s[0] - overlap) / s[2];  // (δ − δ_res)/u_m, exactly 1 at δ_m
        if (!(r > 0.0)) return NormalResponse{};         // at or below the residual overlap: apart
        int k;
        double w;
        shape_weights<T>(p, s[0] / yield_overlap, k, w);
        constexpr int ns = T::ns;
        const double sr = std::sqrt(std::min(r, 1.0)), h = 1.0 / (ns - 1);
        const int q = std::min(static_cast<int>(sr * (ns - 1)), ns - 2);
        const double t = sr * (ns - 1) - q;
        double ga, dga, gb, dgb;
        hermite(t, h, p.g[k][q], p.g[k][q + 1], p.dg[k][q], p.dg[k][q + 1], ga, dga);
        hermite(t, h, p.g[k + 1][q], p.g[k + 1][q + 1], p.dg[k + 1][q], p.dg[k + 1][q + 1], gb, dgb);
        const double g = (1.0 - w) * ga + w * gb, dg = (1.0 - w) * dga + w * dgb;
        NormalResponse out;
        out.force = s[1] * g;
        out.stiffness = s[1] * dg / (2.0 * sr * s[2]);  // dF/dδ = F_m g'(s) ds/dr dr/dδ, ds/dr = 1/(2s)
        if constexpr (finite_sphere<T>) {  // never above the virgin curve (near yield 1 + K h(x) lifts it)
            const NormalResponse v = loading<T>(p, radius, overlap);
            if (v.force < out.force) {
                out.force = v.force;
                out.stiffness = v.stiffness;
            }
        }
        out.contact_radius = out.stiffness / (2.0 * p.pair.effective_modulus);
        out.branch = Branch::unloading;
        return out;
    }
    static NormalResponse update(const Parameters& p, double radius, double overlap, State& s) {
        return with_table(p.calibration, [&](auto table) { return update_with<decltype(table)>(p, radius, overlap, s); });
    }
};

}  // namespace epcontact
