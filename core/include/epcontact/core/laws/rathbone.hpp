// Rathbone-type elastic–plastic law: the structure of Rathbone, Marigo, Dini & van Wachem (2015, Powder Technol.)
// — Hertz to yield, a non-linear elastic–plastic loading branch, elastic unloading on a flattened contact with a
// residual overlap, re-loading along the unloading branch back to the maximum — rebuilt BY THE PAPER'S METHOD with
// OUR forms and constants, fitted to CalculiX FEM of an elastic–perfectly plastic sphere on a rigid flat
// (core/calibration/README.md). The paper's own equations and constants are not available to us; nothing here is
// theirs.
//
// Parameter 0, `calibration`, selects the constants and, with them, the forms: 0 the newest (= 2); 1 those of
// version 0.1.0 (rathbone_calibration.hpp, fitted to the truncated-region small-strain FEM of fem_data/; kept bit
// for bit, so that states saved by 0.1.0 continue as they would have); 2 the fit to the whole-hemisphere
// finite-strain FEM with δ = the approach of the centre (rathbone_calibration_2.hpp, fem_hemisphere/).
// Common: x = δ/δ_y, s = √x, t = s − 1 (δ_y, F_y of Eq. 2 with the project's p_y); ε = δ_y/R of the sphere-on-flat
// problem of the body that yields first (yielding_body.hpp), E′ = E/(1−ν²). For a pair of spheres δ_y and F_y are
// the pair's (E*, R*), and the fit's sphere is the yielding body with its own E′: exact for a sphere on a rigid flat
// and for two identical spheres (the symmetric half problem). A body indented by a harder one (parameters 1
// `radius_ratio` R1/R2 and 2 `pair_rule`) gets calibration 2's pair rule on top: a load factor and a larger elastic
// recovery, fitted to FEM of two deformable spheres (set_pair_rule below; docs/physics.md "Pairs").
// F = min(F_unloading, F_virgin): the unloading branch lies below the virgin curve below δ_m and above it beyond, so
// re-loading retraces it up to δ_m and then continues on the virgin curve, without storing δ_m. The turning point
// is evaluated once, at the first step below a yielded maximum (x_m > 1), with libm's pow.
//
// Calibration 1 (0.1.0):
//   virgin loading, x ≤ 1:   F = F_y x^{3/2}                                  (Hertz)
//                   x > 1:   F = F_y s³ (1 + a t) / (1 + a t + b t²)           (C¹ at x = 1, → linear in x)
//   turning point: ρ = c_r (1 − x_m^−p_r)(1 − x_m^−q_r)(1 + k_r ε x_m^{3/2}),  δ_res = ρ δ_m
//     w = clamp(w_∞ ρ/(w_k + ρ) (1 − k_w √(ε x_m^{3/2})), 0, 1),  u_m = δ_m − δ_res
//     A = w F_m / u_m,  B = (1 − w) F_m / u_m^{3/2}
//   unloading / re-loading, u = δ − δ_res:  F = u (A + B √u) for u > 0, else 0
//     (= F_m r (w + (1 − w)√r), r = u/u_m: between a flat punch (linear) and Hertz on the flattened cap).
//   Parameters P = c0 + c_λ (λ − λ_ref) + c_ν (ν − 0.3), λ = ln(E′/σ_y). Range of the fit: E′/σ_y ≈ 100–2000,
//   ν 0.2–0.4, δ ≤ 100 δ_y and δ/R ≤ 0.02. Beyond the fitted maxima, ρ and w are held at their values at
//   x_fit = clamp(0.03/ε, 2, 150) [our choice: 1.5 times the edge of the FEM data, where ρ ≤ 0.8 for every
//   calibrated material]: else the residual-overlap trend would reach ρ = 1 — no elastic recovery, then an unloading
//   curve above the loading curve, i.e. energy created — near 400 δ_y for steel. Far outside the λ range (a ≤ 0 or
//   b ≤ 0) the law refuses the materials (unsupported).
//
// Calibration 2 (whole hemisphere, finite strain), with Q = √(δ/R) = √(ε x) held beyond δ/R = 0.15:
//   virgin loading:  F = F_y s³ (1 + a t)/(1 + a t + b t² + d t³) · (1 + κ Q)/(1 + g Q³),  t = max(s − 1, 0)
//     (below yield Hertz times the finite-sphere term that the centre approach carries, C¹ at yield; a, b > 0,
//     d, g ≥ 0, so the denominator never vanishes; the curve rises up to δ = R* for every material)
//   turning point, x_h = min(x_m, clamp(0.15/ε, 2, 225)) (the data end at δ/R = 0.1 or 150 δ_y):
//     ρ = min(max(c (1 − x_h^−p)^n (1 + k ε x_h), 1 − (1.5 − w/2)/n_m), 0.95),  n_m = d ln(F_v/S)/d ln δ at δ_m
//     w = clamp(w_∞ (1 − x_h^−q)(1 − k_w √(ε x_h)), 0, 0.5)
//     (the middle term of ρ is 0 at yield and acts only just above it: the branch must leave δ_m at least as
//     steeply as the virgin curve)
//   unloading / re-loading: F = F_m (S(δ)/S(δ_m)) r^{3/2} (1 + w − w √r) = S(δ) u^{3/2} (A − B √u),
//     S = (1 + κ Q)/(1 + g Q³) the size factor of the virgin curve, A = (1 + w) F_m/(S_m u_m^{3/2}),
//     B = w F_m/(S_m u_m²), for u > 0, else 0 (with S, an unloading from just above yield retraces the virgin
//     curve as one from below yield does). u^{3/2}(A − B √u) peaks at √u = 0.75 A/B (> 2 √u_m for w ≤ 0.5), so
//     re-loading rejoins the virgin curve where F_virgin ≤ F_unloading or, at the latest, at √u = τ A/B,
//     τ = 0.5/1.5 (= √u_m for w = 0.5, beyond it for smaller w, below the peak): the fit's check
//     (form_study.checks) shows the branch above the virgin curve from δ_m to there for every material, so
//     re-loading leaves it at δ_m.
//   Parameters P = P0 + P_Y Y + P_ν (ν − 0.3), Y = 10 √ε, with Y clamped to [0, 0.8] and ν to [0.15, 0.45]
//   (outside: the coefficients of the box's edge; ε itself stays the material's). Fitted on E/σ_y 30–3000, ν
//   0.15–0.45, δ ≤ min(150 δ_y, 0.1 R).
// Contact radius: √(R* δ) on virgin loading (a_max² = R* δ_max, docs/physics.md "rathbone"); on unloading the
// elastic (Sneddon) relation dF/dδ = 2E* a, which holds for the elastic unloading of any axisymmetric contact.
// State (3 doubles; all zero = fresh; the same slot names for both calibrations, docs/state.md):
//   virgin mode    (slot 2 == 0): slot 0 = δ_m, slot 1 = F_m
//   unloading mode (slot 2 >  0): slot 0 = δ_res; calibration 1: slot 1 = A [N/m], slot 2 = B [N/m^1.5];
//                                 calibration 2: slot 1 = B [N/m²] (0 when w = 0), slot 2 = A [N/m^1.5]
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "epcontact/core/error.hpp"
#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/law_setup.hpp"
#include "epcontact/core/laws/common/law_parameters.hpp"
#include "epcontact/core/material.hpp"
#include "epcontact/core/response.hpp"
#include "epcontact/core/stored_state.hpp"
#include "epcontact/core/laws/common/yielding_body.hpp"
#include "epcontact/core/calibration/rathbone_calibration.hpp"
#include "epcontact/core/calibration/rathbone_calibration_2.hpp"
#include "epcontact/core/calibration/rathbone_pair_rule.hpp"

namespace epcontact {

struct Rathbone {
    static constexpr LawId id{3}; // EPC_LAW_RATHBONE
    static constexpr const char* name = "rathbone";
    static constexpr const char* source =
        "structure of Rathbone, Marigo, Dini & van Wachem (2015) Powder Technol.; constants: epcontact's own "
        "CalculiX FEM calibration (core/calibration), not the paper's";
    static constexpr bool closed_form = true;
    static constexpr bool yields = true;
    static constexpr int state_size = 3;
    // Slot 0 is the maximum overlap while loading, the residual overlap once unloading (see the mode rule above).
    static constexpr std::array<const char*, 3> slot_names{"max_overlap_m_or_residual_overlap_m",
                                                           "max_force_N_or_linear_coefficient_N_per_m",
                                                           "unloading_coefficient_N_per_m1.5_or_0"};
    static constexpr std::array<ParameterSpec, 3> parameter_specs{
        choice_parameter("calibration",
                         "constants: 0 the newest (= 2), 1 those of version 0.1.0 (truncated-region small-strain FEM), "
                         "2 the whole-hemisphere finite-strain FEM (centre approach)",
                         3),
        real_parameter("radius_ratio",
                       "R1/R2, the radius of the sphere of material1 over that of material2 (pairs of spheres; the "
                       "pair rule's indentation share depends on it)",
                       "", 1.0, 0.0, false, 1e6, true),
        choice_parameter("pair_rule",
                         "0 the FEM-fitted pair rule of calibration 2 (load factor and elastic recovery of a body "
                         "indented by a harder one), 1 the plain mapping (R*, E* and the body that yields first)",
                         2)};
    static constexpr int newest_calibration = 2;
    using State = std::array<double, state_size>;

    // Calibration set 2 (rathbone_calibration_2.hpp): its own virgin, residual and unloading forms (header comment).
    struct Set2 {
        double a, b, d;             // virgin shape (1 + a t)/(1 + a t + b t² + d t³)
        double size_q;              // √ε: Q = √(δ/R) = √ε s of the sphere-on-flat problem
        double size_s_hold;         // s beyond which Q is held (δ/R = RATIO_HOLD)
        double kappa, g;            // size factor (1 + κ Q)/(1 + g Q³)
        double res_c, res_p, res_n, res_k_eps;  // ρ = c (1 − x_h^−p)^n (1 + k ε x_h)
        double w_inf, w_q, w_k;     // w = w_inf (1 − x_h^−q)(1 − k_w √(ε x_h))
        double x_hold;              // x_h = min(x_m, x_hold)
        double pair_k;              // pair rule: C = 1 + pair_k min(δ/R*, RATIO_HOLD), pair_k = k ι (0: none)
        double pair_s_hold;         // s beyond which δ/R* is held (δ/R* = RATIO_HOLD)
    };

    struct Parameters {
        using law = Rathbone;
        PairProperties pair;
        double yield_ratio;        // δ_y / R*
        double yield_force_factor; // F_y / R*² = (4/3) E* (δ_y/R*)^{3/2}
        double load_a, load_b;
        double residual_c, residual_p, residual_q, residual_k;
        double shape_w_inf, shape_w_k, shape_k;
        double root_yield_ratio;   // √(δ_y / R*): a = R* √(δ_y/R*) √x
        double yield_stiffness_factor; // F_y / (δ_y R*)
        double epsilon;            // δ_y/R of the sphere-on-flat problem of the yielding body
        double fitted_max_ratio;   // x_fit: turning points beyond it take ρ and w from x_fit
        int calibration;           // 1 or 2: which constants, and with them which forms
        double stored_force_scale; // 1 (set 1), 1/(1 + κ √RATIO_HOLD) (set 2): a stored F_m times it is <= Hertz
        Set2 set2;
    };

    static double calibrated(double c0, double c_lambda, double c_nu, double lambda, double nu) {
        return c0 + c_lambda * (lambda - calibration::RATHBONE_LAMBDA_REF) + c_nu * (nu - 0.3);
    }

    static double calibrated2(double c0, double c_y, double c_nu, double y, double nu) {
        return c0 + c_y * y + c_nu * (nu - 0.3);
    }

    static Parameters make(const LawSetup& setup) {
        using namespace calibration;
        Parameters p{};
        const double chosen = read_parameter<Rathbone>(setup, 0);
        p.calibration = chosen == 0.0 ? newest_calibration : static_cast<int>(chosen);
        p.pair = pair_properties(setup, yields);
        p.yield_ratio = yield_overlap_per_radius(p.pair.effective_modulus, p.pair.yield_pressure);
        p.yield_force_factor = yield_force_per_radius_squared(p.pair.effective_modulus, p.yield_ratio);
        p.root_yield_ratio = std::sqrt(p.yield_ratio);
        p.yield_stiffness_factor = p.yield_force_factor / p.yield_ratio;
        const YieldingBody body = yielding_body(setup);
        const double lambda = std::log(body.plane_strain_modulus / body.yield_stress), nu = body.poisson_ratio;
        p.load_a = calibrated(RATHBONE_LOAD_A_C0, RATHBONE_LOAD_A_CLAM, RATHBONE_LOAD_A_CNU, lambda, nu);
        p.load_b = calibrated(RATHBONE_LOAD_B_C0, RATHBONE_LOAD_B_CLAM, RATHBONE_LOAD_B_CNU, lambda, nu);
        p.residual_c = calibrated(RATHBONE_RES_C_C0, RATHBONE_RES_C_CLAM, RATHBONE_RES_C_CNU, lambda, nu);
        p.residual_p = calibrated(RATHBONE_RES_P_C0, RATHBONE_RES_P_CLAM, RATHBONE_RES_P_CNU, lambda, nu);
        p.residual_q = calibrated(RATHBONE_RES_Q_C0, RATHBONE_RES_Q_CLAM, RATHBONE_RES_Q_CNU, lambda, nu);
        p.residual_k = calibrated(RATHBONE_RES_K_C0, RATHBONE_RES_K_CLAM, RATHBONE_RES_K_CNU, lambda, nu);
        p.shape_w_inf = calibrated(RATHBONE_UNL_W_INF_C0, RATHBONE_UNL_W_INF_CLAM, RATHBONE_UNL_W_INF_CNU, lambda, nu);
        p.shape_w_k = calibrated(RATHBONE_UNL_W_K_C0, RATHBONE_UNL_W_K_CLAM, RATHBONE_UNL_W_K_CNU, lambda, nu);
        p.shape_k = calibrated(RATHBONE_UNL_K_C0, RATHBONE_UNL_K_CLAM, RATHBONE_UNL_K_CNU, lambda, nu);
        p.epsilon = yield_overlap_per_radius(body.plane_strain_modulus, body.yield_pressure_factor * body.yield_stress);
        p.fitted_max_ratio = std::clamp(0.03 / p.epsilon, 2.0, 150.0);
        p.stored_force_scale = 1.0;
        if (p.calibration == 2) {
            make_set2(p, nu);
            if (read_parameter<Rathbone>(setup, 2) == 0.0)
                set_pair_rule(p, indentation_share(setup, read_parameter<Rathbone>(setup, 1)));
            return p;
        }
        // Far outside the fitted λ range the linear trends could turn the loading curve non-monotone or singular;
        // the denominator 1 + a t + b t² and the large-x slope a/b must stay positive.
        if (!(p.load_a > 0.0 && p.load_b > 0.0))
            fail(Status::unsupported, "rathbone: E'/sigma_y = " + format_value(std::exp(lambda)) + " and nu = " +
                                          format_value(nu) + " are too far outside the calibrated range "
                                                             "(E'/sigma_y 50-2000, nu 0.2-0.4)");
        return p;
    }

    // The pair rule (docs/physics.md "Pairs"; our rule, its two constants fitted to the pair FEM by
    // core/calibration/fit_pair_rule.py). A yielding body pressed by a harder curved one is indented rather than
    // flattened: the FEM carries more force than the flattened sphere-on-flat problem at the same δ/R*, growing with
    // δ/R* (by 12 % at δ/R* = 0.09 for an elastic sphere on an equal soft one), and recovers more on unloading
    // (26 % there). Both are taken as a load factor C = 1 + k ι δ/R* on every branch, folded into the size factor S
    // so the unloading branch carries it as it carries S, and an elastic recovery δ_m − δ_res scaled by C(δ_m)^n.
    // With ι = 0 (a flat, identical spheres, equal yield pressures) nothing changes, bit for bit.
    static void set_pair_rule(Parameters& p, double share) {
        using namespace calibration;
        p.set2.pair_k = RATHBONE2_PAIR_LOAD * share;
        p.set2.pair_s_hold = std::sqrt(RATHBONE2_RATIO_HOLD / p.yield_ratio);
        p.stored_force_scale /= 1.0 + p.set2.pair_k * RATHBONE2_RATIO_HOLD;
    }

    // Set 2: coefficients at Y = 10√ε and ν, both clamped to the calibrated box (outside it the law keeps the
    // coefficients of its edge; ε itself, in the size and residual terms, is the material's own).
    static void make_set2(Parameters& p, double nu_body) {
        using namespace calibration;
        Set2& q = p.set2;
        const double eps = p.epsilon;
        const double y = std::clamp(10.0 * std::sqrt(eps), 0.0, RATHBONE2_Y_MAX);
        const double nu = std::clamp(nu_body, RATHBONE2_NU_MIN, RATHBONE2_NU_MAX);
        q.a = calibrated2(RATHBONE2_LOAD_A_C0, RATHBONE2_LOAD_A_CY, RATHBONE2_LOAD_A_CNU, y, nu);
        q.b = calibrated2(RATHBONE2_LOAD_B_C0, RATHBONE2_LOAD_B_CY, RATHBONE2_LOAD_B_CNU, y, nu);
        q.d = calibrated2(RATHBONE2_LOAD_D_C0, RATHBONE2_LOAD_D_CY, RATHBONE2_LOAD_D_CNU, y, nu);
        q.kappa = calibrated2(RATHBONE2_LOAD_KAPPA_C0, RATHBONE2_LOAD_KAPPA_CY, RATHBONE2_LOAD_KAPPA_CNU, y, nu);
        q.g = calibrated2(RATHBONE2_LOAD_G_C0, RATHBONE2_LOAD_G_CY, RATHBONE2_LOAD_G_CNU, y, nu);
        q.res_c = calibrated2(RATHBONE2_RES_C_C0, RATHBONE2_RES_C_CY, RATHBONE2_RES_C_CNU, y, nu);
        q.res_p = calibrated2(RATHBONE2_RES_P_C0, RATHBONE2_RES_P_CY, RATHBONE2_RES_P_CNU, y, nu);
        q.res_n = calibrated2(RATHBONE2_RES_N_C0, RATHBONE2_RES_N_CY, RATHBONE2_RES_N_CNU, y, nu);
        q.res_k_eps = calibrated2(RATHBONE2_RES_K_C0, RATHBONE2_RES_K_CY, RATHBONE2_RES_K_CNU, y, nu) * eps;
        q.w_inf = calibrated2(RATHBONE2_UNL_W_INF_C0, RATHBONE2_UNL_W_INF_CY, RATHBONE2_UNL_W_INF_CNU, y, nu);
        q.w_q = calibrated2(RATHBONE2_UNL_Q_C0, RATHBONE2_UNL_Q_CY, RATHBONE2_UNL_Q_CNU, y, nu);
        q.w_k = calibrated2(RATHBONE2_UNL_K_W_C0, RATHBONE2_UNL_K_W_CY, RATHBONE2_UNL_K_W_CNU, y, nu);
        q.size_q = std::sqrt(eps);
        q.size_s_hold = std::sqrt(RATHBONE2_RATIO_HOLD / eps);
        q.x_hold = std::clamp(RATHBONE2_RATIO_HOLD / eps, 2.0, RATHBONE2_X_HOLD_MAX);
        // (1 + κ Q)/(1 + g Q³) <= 1 + κ Q <= 1 + κ √RATIO_HOLD and the shape factor is <= 1: F <= that times Hertz.
        p.stored_force_scale = 1.0 / (1.0 + q.kappa * std::sqrt(RATHBONE2_RATIO_HOLD));
        // The generator checks these over the whole box (form_study.checks); kept here as the law's own guard.
        if (!(q.a > 0.0 && q.b > 0.0 && q.d >= 0.0 && q.g >= 0.0 && q.kappa >= 0.0 && q.res_c > 0.0 && q.res_p > 0.0 &&
              q.res_n > 0.0 && q.w_q > 0.0))
            fail(Status::unsupported, "rathbone: calibration 2 gives an invalid curve for nu = " + format_value(nu_body));
    }

    template <class T>
    struct Loading {
        T force, stiffness, contact_radius;
        mask_t<T> yielded;  // x > 1: the plastic branch
        T root_x, size, dsize;  // calibration 2 only: s = √x, the size factor S and dS/ds (0 for calibration 1)
    };

    // Virgin curve at overlap ≥ 0 of the law's calibration (the same for every contact of a law). Written without
    // branches: below yield t is clamped to 0. Lane-generic (kernels/lanes.hpp).
    template <class T>
    static Loading<T> loading(const Parameters& p, T radius, T overlap) {
        return p.calibration == 2 ? loading2(p, radius, overlap) : loading1(p, radius, overlap);
    }

    // Set 1 (0.1.0): one square root and two divisions (x and 1/den); below yield shape = 1, Hertz's F_y x^{3/2}.
    template <class T>
    static Loading<T> loading1(const Parameters& p, T radius, T overlap) {
        const T x = overlap / (p.yield_ratio * radius), s = root(x);
        const mask_t<T> yielded = x > 1.0;
        const T t = choose(yielded, s - 1.0, T(0.0));
        const T numerator = 1.0 + p.load_a * t, inverse_denominator = 1.0 / (numerator + p.load_b * t * t);
        const T shape = numerator * inverse_denominator;  // F = F_y s³ · shape(t)
        // d(shape)/dt = (a·den − num·(a + 2 b t))/den² = −b t (2 + a t)/den².
        const T dshape = -p.load_b * t * (2.0 + p.load_a * t) * inverse_denominator * inverse_denominator;
        Loading<T> r{};
        r.contact_radius = radius * p.root_yield_ratio * s;  // √(R* δ)
        r.force = p.yield_force_factor * radius * radius * x * s * shape;
        // dF/dδ = F_y/δ_y · d(s³ shape)/ds · ds/dx = F_y/δ_y · s (1.5 shape + 0.5 s dshape); Hertz's 1.5 F_y s/δ_y
        // below yield. (No division by s, which may underflow to 0.)
        r.stiffness = p.yield_stiffness_factor * radius * s * (1.5 * shape + 0.5 * s * dshape);
        r.yielded = yielded;
        return r;
    }

    // Set 2: F = F_y s³ N/D, N = (1 + a t)(1 + κ Q), D = (1 + a t + b t² + d t³)(1 + g Q³), Q = √ε min(s, s_hold):
    // one square root and two divisions (x and 1/D), as set 1. Below yield t = 0 and F = F_Hertz (1 + κ Q)/(1 + g Q³).
    template <class T>
    static Loading<T> loading2(const Parameters& p, T radius, T overlap) {
        const Set2& c = p.set2;
        const T x = overlap / (p.yield_ratio * radius), s = root(x);
        const mask_t<T> yielded = x > 1.0, held = s > c.size_s_hold;
        const T zero(0.0);
        const T t = choose(yielded, s - 1.0, zero);
        const T q = c.size_q * choose(held, T(c.size_s_hold), s);
        const T dq = choose(held, zero, T(c.size_q));  // dQ/ds
        const T shape_num = 1.0 + c.a * t, shape_den = shape_num + t * t * (c.b + c.d * t);
        // pair rule: C = 1 + k_p δ/R* = 1 + k_p (δ_y/R*) s², held beyond s_hold (1 and dC/ds = 0 for k_p = 0)
        const mask_t<T> pair_held = s > c.pair_s_hold;
        const T pair_s = choose(pair_held, T(c.pair_s_hold), s);
        const T pair = 1.0 + c.pair_k * p.yield_ratio * pair_s * pair_s;
        const T dpair = choose(pair_held, zero, 2.0 * c.pair_k * p.yield_ratio * s);
        const T size_plain = 1.0 + c.kappa * q, size_num = size_plain * pair, size_den = 1.0 + c.g * q * q * q;
        const T num = shape_num * size_num, inverse_den = 1.0 / (shape_den * size_den);
        const T shape = num * inverse_den;
        // dN/ds and dD/ds (dt/ds = 1 above yield, 0 below).
        const T da = choose(yielded, T(c.a), zero);
        // (the pair terms are added last, so that with k_p = 0 every product is the plain one, bit for bit)
        const T dnum = da * size_num + shape_num * c.kappa * dq * pair + shape_num * size_plain * dpair;
        const T dden = (da + t * (2.0 * c.b + 3.0 * c.d * t)) * size_den + shape_den * 3.0 * c.g * q * q * dq;
        const T dshape = (dnum - shape * dden) * inverse_den;
        Loading<T> r{};
        r.contact_radius = radius * p.root_yield_ratio * s;
        r.force = p.yield_force_factor * radius * radius * x * s * shape;
        r.stiffness = p.yield_stiffness_factor * radius * s * (1.5 * shape + 0.5 * s * dshape);
        r.yielded = yielded;
        // S = (1 + κ Q)/(1 + g Q³) and dS/ds, for the unloading branch (1/(1 + g Q³) = shape_den/D: no division).
        const T inverse_size_den = shape_den * inverse_den;
        r.root_x = s;
        r.size = size_num * inverse_size_den;
        r.dsize = ((c.kappa * pair - r.size * 3.0 * c.g * q * q) * dq + size_plain * dpair) * inverse_size_den;
        return r;
    }

    static State turning_point(const Parameters& p, double radius, double max_overlap, double max_force) {
        return p.calibration == 2 ? turning_point2(p, radius, max_overlap, max_force)
                                  : turning_point1(p, radius, max_overlap, max_force);
    }

    // Set 2: (δ_res, B, A) of F = S(δ) u^{3/2} (A − B √u) = F_m (S(δ)/S(δ_m)) r^{3/2} (1 + w − w √r), from a yielded
    // maximum. The branch carries the virgin curve's size factor S, so an unloading from just above yield retraces
    // the virgin curve (ρ → 0, w → 0 there). ρ is raised where needed so that the branch leaves δ_m at least as
    // steeply as the virgin curve: 1.5 − w/2 ≥ n (1 − ρ), n = d ln(F_v/S)/d ln δ at δ_m (≤ 1.5; the bound is 0 at
    // yield and acts only just above it); re-loading then meets the virgin curve at δ_m and rises above it beyond.
    static State turning_point2(const Parameters& p, double radius, double max_overlap, double max_force) {
        using namespace calibration;
        const Set2& c = p.set2;
        const double xm = std::min(max_overlap / (p.yield_ratio * radius), c.x_hold);
        const double w = std::clamp(c.w_inf * (1.0 - std::pow(xm, -c.w_q)) * (1.0 - c.w_k * std::sqrt(p.epsilon * xm)),
                                    0.0, RATHBONE2_W_MAX);
        double fitted = c.res_c * std::pow(1.0 - std::pow(xm, -c.res_p), c.res_n) * (1.0 + c.res_k_eps * xm);
        const Loading<double> v = loading2(p, radius, max_overlap);
        if (c.pair_k > 0.0) {  // pair rule: the recovery 1 − ρ times C(δ_m)^n, C(δ_m) = 1 + k_p min(δ_m/R*, hold)
            const double load = 1.0 + c.pair_k * std::min(max_overlap / radius, RATHBONE2_RATIO_HOLD);
            // at most a full recovery (ρ ≥ 0): far beyond the fit (E/σ_y ~ 10, δ/R* ≥ 0.15) C^n (1 − ρ) exceeds 1
            fitted = std::max(1.0 - std::pow(load, RATHBONE2_PAIR_RECOVERY_EXPONENT) * (1.0 - fitted), 0.0);
        }
        // d ln F_v/d ln δ minus d ln S/d ln δ = (dS/ds)(s/2)/S, at δ_m
        const double exponent = v.stiffness * max_overlap / v.force - 0.5 * v.root_x * v.dsize / v.size;
        const double rho = std::min(std::max(fitted, 1.0 - (1.5 - 0.5 * w) / exponent), RATHBONE2_RHO_MAX);
        const double residual = rho * max_overlap, recovery = max_overlap - residual;
        const double root_recovery = std::sqrt(recovery), scaled = max_force / v.size;
        return State{residual, w * scaled / (recovery * recovery), (1.0 + w) * scaled / (recovery * root_recovery)};
    }

    // Set 1: (δ_res, A, B) of the unloading branch from a yielded maximum (x_m > 1).
    static State turning_point1(const Parameters& p, double radius, double max_overlap, double max_force) {
        const double xm = std::min(max_overlap / (p.yield_ratio * radius), p.fitted_max_ratio);
        const double geometric = p.epsilon * xm * std::sqrt(xm);  // ε x_m^{3/2}
        const double rho = p.residual_c * (1.0 - std::pow(xm, -p.residual_p)) * (1.0 - std::pow(xm, -p.residual_q)) *
                           (1.0 + p.residual_k * geometric);
        const double w = std::clamp(p.shape_w_inf * rho / (p.shape_w_k + rho) * (1.0 - p.shape_k * std::sqrt(geometric)),
                                    0.0, 1.0);
        const double residual = rho * max_overlap, recovery = max_overlap - residual;
        return State{residual, w * max_force / recovery, (1.0 - w) * max_force / (recovery * std::sqrt(recovery))};
    }

    // All finite and >= 0, and a force needs an overlap (& rather than &&: the batch's validation pass stays
    // branch-free).
    // Bounded as stored_state.hpp says: overlaps <= R*; in virgin mode F_m <= the Hertz force at δ_m (the rational
    // loading curve of calibration 1 lies below Hertz; that of calibration 2 below 1 + κ √0.15 times Hertz, the
    // bound of its size term); in unloading mode both coefficients below the stored-coefficient bound.
    // Lane-generic (kernels/lanes.hpp).
    template <class T>
    static mask_t<T> state_valid(const Parameters& p, T radius, const std::array<T, state_size>& s) noexcept {
        using M = mask_t<T>;
        const M unloading = s[2] > 0.0;
        const M virgin_valid =
            stored_force_valid(s[1] * p.stored_force_scale, p.pair.effective_modulus, radius, s[0]) & (s[2] == 0.0);
        const M unloading_valid = stored_coefficient_valid(s[1]) & stored_coefficient_valid(s[2]);
        return stored_overlap_valid(s[0], radius) & ((unloading & unloading_valid) | ((!unloading) & virgin_valid)) &
               (!((s[2] == 0.0) & (s[1] > 0.0) & (s[0] == 0.0)));
    }
    static std::string state_message(const Parameters& p, double radius, const State& s) {
        return std::string("(") + slot_names[0] + " = " + format_value(s[0]) + ", " + slot_names[1] + " = " +
               format_value(s[1]) + ", " + slot_names[2] + " = " + format_value(s[2]) +
               "): all finite and >= 0, slot 0 <= effective_radius = " + format_value(radius) +
               " m, a maximum force <= " + (p.calibration == 2 ? format_value(1.0 / p.stored_force_scale) + " times " : std::string()) +
               "the Hertz force at the maximum overlap, coefficients <= 1e200, and a force needs an overlap";
    }

    // Evaluates the virgin and the unloading curve for every contact and selects (the mode rule of the header
    // comment); only the first step below a yielded maximum, once per unloading, computes the turning point (with
    // libm's pow, lane by lane). Lane-generic (kernels/lanes.hpp): the handle, the scalar and the vector batch
    // kernel all run this code.
    template <class T>
    static LaneResponse<T> update_lanes(const Parameters& p, T radius, T overlap, std::array<T, state_size>& s) {
        using M = mask_t<T>;
        const M touching = overlap > 0.0;
        const T zero(0.0);
        const T depth = choose(touching, overlap, zero);
        // Below a maximum that never yielded the contact unloads along Hertz, i.e. the virgin curve itself; a
        // maximum whose force underflowed has nothing to unload either.
        const M turning = (!(s[2] > 0.0)) & touching & (overlap < s[0]) & (s[0] > p.yield_ratio * radius);
        where_each(
            turning,
            [&p](double& r, double& s0, double& s1, double& s2) {
                const State next = turning_point(p, r, s0, s1);
                if (next[2] > 0.0) {
                    s0 = next[0];
                    s1 = next[1];
                    s2 = next[2];
                }
            },
            radius, s[0], s[1], s[2]);
        const M unloading_mode = s[2] > 0.0;
        const Loading<T> virgin = loading(p, radius, depth);
        const T u = depth - s[0];
        const M on_unloading_curve = u > 0.0;
        const T recovery = choose(on_unloading_curve, u, zero), root_recovery = root(recovery);
        T unloading_force = zero, unloading_stiffness = zero;
        M rejoin = unloading_mode;
        if (p.calibration == 2) {
            // F = S(δ) u^{3/2} (A − B √u), slot 1 = B, slot 2 = A. The branch rises above the virgin curve at δ_m,
            // and re-loading rejoins the virgin curve there, or at the latest at √u = τ A/B, τ = W_MAX/(1 + W_MAX)
            // (≥ √u_m for every w ≤ W_MAX, below the peak of u^{3/2} (A − B √u) at √u = 0.75 A/B).
            // F = S G, G = u^{3/2} (A − B √u); dF/dδ = S dG/du + G dS/ds / (2 s δ_y) (s > 0 wherever u > 0).
            const T branch = recovery * root_recovery * (s[2] - s[1] * root_recovery);
            const T dbranch = root_recovery * (1.5 * s[2] - 2.0 * s[1] * root_recovery);
            const T ds_ddelta = 0.5 / (choose(virgin.root_x > 0.0, virgin.root_x, T(1.0)) * (p.yield_ratio * radius));
            unloading_force = virgin.size * branch;
            unloading_stiffness = virgin.size * dbranch + branch * virgin.dsize * ds_ddelta;
            constexpr double tau = calibration::RATHBONE2_W_MAX / (1.0 + calibration::RATHBONE2_W_MAX);
            rejoin = unloading_mode & touching & on_unloading_curve &
                     ((virgin.force <= unloading_force) | (s[1] * root_recovery >= tau * s[2]));
        } else {
            unloading_force = recovery * (s[1] + s[2] * root_recovery);
            unloading_stiffness = s[1] + 1.5 * s[2] * root_recovery;
            // Re-loading past the maximum: the unloading curve rises above the virgin curve exactly at δ_m.
            rejoin = unloading_mode & touching & on_unloading_curve & (virgin.force <= unloading_force);
        }
        const M new_maximum = (!unloading_mode) & touching & (overlap >= s[0]);
        const M on_virgin = touching & ((!unloading_mode) | rejoin);
        const M unloading = touching & unloading_mode & (!rejoin) & on_unloading_curve;
        const M store = new_maximum | rejoin;
        s[0] = choose(store, depth, s[0]);
        s[1] = choose(store, virgin.force, s[1]);
        s[2] = choose(rejoin, zero, s[2]);
        LaneResponse<T> r{};
        r.force = choose(on_virgin, virgin.force, choose(unloading, unloading_force, zero));
        r.stiffness = choose(on_virgin, virgin.stiffness, choose(unloading, unloading_stiffness, zero));
        r.contact_radius = choose(on_virgin, virgin.contact_radius,
                                  choose(unloading, unloading_stiffness / (2.0 * p.pair.effective_modulus), zero));
        r.branch = choose(on_virgin,
                          choose(virgin.yielded, T(branch_code(Branch::plastic)), T(branch_code(Branch::elastic))),
                          choose(unloading, T(branch_code(Branch::unloading)), T(branch_code(Branch::separated))));
        return r;
    }
    EPC_SCALAR_INLINE static NormalResponse update(const Parameters& p, double radius, double overlap, State& s) {
        return to_response(update_lanes(p, radius, overlap, s));
    }
};

}  // namespace epcontact
