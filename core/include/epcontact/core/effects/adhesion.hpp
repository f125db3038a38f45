// Adhesion: JKR (Johnson, Kendall & Roberts 1971, Proc. R. Soc. A 324:301) on the contact's elastic curve
// (docs/physics.md, the adhesion effect).
//
// Surface energy: the user gives Γ, the surface energy of each of the two surfaces (J/m²); the work of adhesion of
// the pair is w = 2Γ (Dupré, identical surfaces), so the JKR pull-off force is (3/2) π w R = 3 π Γ R, the form of
// Thornton & Ning (1998). Dissimilar surfaces: give the pair's Γ = w/2, e.g. Γ = √(Γ1 Γ2) (the geometric-mean rule).
//
// JKR in parametric form, contact radius a on a curvature radius R (Johnson, Contact Mechanics 1985, Sect. 5.5):
//   F(a) = 4E* a³/(3R) − √(8π w E* a³),   δ(a) = a²/R − √(2π w a/E*).
// With the scales a_s³ = 2π w R²/E*, δ_s = a_s²/R, x = a/a_s, t = √x, y = δ/δ_s:
//   y = t⁴ − t,   F = π w R ((8/3) t⁶ − 4 t³),
// so the JKR contact at overlap δ is the largest root of the quartic t⁴ − t − y = 0, solved in closed form (Ferrari:
// the resolvent cubic m³ + y m − 1/8 = 0 by Cardano, then t = (√(2m) + √(√(2/m) − 2m))/2; derived, checked against
// the parametric form in tests/effects/test_adhesion.cpp). Landmarks (derived): zero overlap at t = 1 (F = −(8/9)·(3/2)πwR);
// the largest pull, −(3/2) π w R, at t³ = 3/4; under overlap control the contact ends where dδ/da = 0, at
// t³ = 1/4, y_f = −3/4^{4/3} (δ_f = −(3/4)(π² w² R/E*²)^{1/3}), with F = −(5/6) π w R.
//
// Verified physics: JKR itself (above; the elastic contact, every law below yield) and, for laws whose unloading is
// Hertzian, Thornton & Ning's (1998, Powder Technol. 99:154) unloading along JKR on the flattened curvature radius.
//
// Elastic–plastic contacts (our rule, docs/physics.md): the contact's elastic curve is the Hertz curve through the
// normal law's latest maximum (δ_m, F_m, a_m), on the curvature radius R_p = 4E* a_m³/(3F_m) (Thornton 1997's
// unloading radius, which Thornton & Ning 1998 use for the adhesive unloading) from the origin δ_p = δ_m − a_m²/R_p.
// Below the maximum (a fixed state) the adhesive force is the normal law's force plus the JKR correction of that
// curve, a function of the overlap only,
//   F = F_law(δ) + F_JKR(R_p, u) − F_Hertz(R_p, max(u, 0)),   u = δ − δ_p,
// which is JKR itself for an elastic contact (R_p = R*, δ_p = 0), JKR on R_p for `thornton` and every law whose
// unloading is Hertzian (the correction cancels the law's force exactly), and the law's own curve plus JKR's pull for
// the others; with w → 0 it returns the bare law. On virgin loading beyond yield, where (R_p, δ_p) move with the
// maximum, the adhesive force is the derivative along the law's loading curve of the correction's energy
// Φ(u_m; R_p) (jkr_correction_energy, u_m = a_m²/R_p), so the work adhesion does on the way in up to any maximum is
// exactly the energy the pull-off along that maximum's curve takes back: a closed load–unload–pull-off path
// dissipates the law's own hysteresis plus the JKR hysteresis of the contact's formation, never less, on every law.
// A contact persists at δ < δ_p until δ_f of its curve (attached flag), and forms again only once δ ≥ δ_p (no
// attraction at a distance: JKR's jump into contact).
// State: attached (0/1), R_p (0 = never yielded: R*), δ_p — all scalars, unchanged when the bodies swap.
//
// DMT (Derjaguin, Muller & Toporov 1975, J. Colloid Interface Sci. 53:314), the option for stiff pairs of small Tabor
// number: the contact is Hertz's and the attraction acts outside it, 2π w R in Derjaguin's approximation, so
//   F = F_Hertz(R, δ) − 2π w R   while δ ≥ 0,   0 at δ < 0;   pull-off force 2π w R at δ = 0.
// On the same elastic curve (R_p, δ_p) as JKR (ours): F = F_law(δ) − 2π w R_p while u ≥ 0 (DMT itself below yield;
// for Hertzian unloading, DMT on R_p), and on virgin loading beyond yield the derivative of the correction's energy
// Φ = −2π w R_p u_m along the loading curve, the same energy rule as JKR's, so no closed cycle gains energy. A DMT
// contact ends where its contact area does (u = 0): no neck at negative overlap, no hysteresis of its formation.
// Which model applies: Tabor's (1977, J. Colloid Interface Sci. 58:2) μ = (R w²/(E*² z0³))^{1/3}; DMT for μ ≲ 0.1,
// JKR for μ ≳ 5 (Johnson & Greenwood 1997, J. Colloid Interface Sci. 192:326, the adhesion map).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "epcontact/core/effects/effects.hpp"
#include "epcontact/core/error.hpp"
#include "epcontact/core/kernels/lane_math.hpp"
#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/laws/hertz.hpp"
#include "epcontact/core/response.hpp"

namespace epcontact {

// The adhesion update is lane-generic (kernels/lanes.hpp): written once over T, run with T = double by the handle
// and the scalar batch kernel, and with T = a SIMD vector by the vector batch kernel (core/src/vector_batch.cpp),
// which gives the same bits: its only operations beyond + − × ÷ and √ are the cube root (kernels/lane_math.hpp's
// cube_root: glibc's algorithm step for step on every lane, libm's bits), and libm's expm1/log1p, called lane by
// lane (where_each). Branches are masks; any(mask) lets one contact skip the branches it is not on, some(mask) ends
// a loop when every lane is done.

// larger_of and smaller_of (kernels/lanes.hpp) are the lane-generic larger and smaller.

// One JKR contact of curvature radius R at overlap δ (measured from where its elastic curve starts).
template <class T>
struct JkrPoint {
    mask_t<T> in_contact;
    T root;           // t = √(a/a_s)
    T scale;          // δ_s
    T force;
    T stiffness;      // dF/dδ along the curve (negative beyond the largest pull)
    T contact_radius;
};

// y_f = −3/4^{4/3}: the end of the JKR curve under overlap control, in units of δ_s (derived, see above).
inline double jkr_separation_overlap_scaled() { return -0.75 * std::cbrt(0.25); }

// δ_s = (2π w/E*)^{2/3} R^{1/3}: the overlap scale of a JKR contact.
template <class T>
T jkr_overlap_scale(double effective_modulus, double work_of_adhesion, T radius) {
    const double r = 2.0 * M_PI * work_of_adhesion / effective_modulus;
    return cube_root(r * r * radius);
}

// The JKR contact at overlap δ; `attached` says whether it already existed (then it persists down to δ_f, else it
// forms only at δ ≥ 0). Lanes out of contact hold no meaningful values (the caller selects the bare response).
template <class T>
JkrPoint<T> jkr_point(double effective_modulus, double work_of_adhesion, T radius, T overlap, mask_t<T> attached) {
    JkrPoint<T> p;
    p.scale = jkr_overlap_scale(effective_modulus, work_of_adhesion, radius);
    const T y = overlap / p.scale;
    p.in_contact = (y >= 0.0) | (attached & (y >= jkr_separation_overlap_scaled()));
    if (!any(p.in_contact)) return p;
    const mask_t<T> huge = y > 1e30;
    T t = root(root(y)); // t⁴ = y + t: the correction t/(4y) is below double precision
    if (any(!huge)) {
        // m³ + y m − 1/8 = 0: one real root for y ≥ y_f (its discriminant 1/256 + y³/27 ≥ 0 there).
        const T disc = root(larger_of(T(0.0), 1.0 / 256.0 + y * y * y / 27.0));
        const T u = cube_root(1.0 / 16.0 + disc), v = -y / (3.0 * u);
        // For y ≥ 0 u + v cancels (both ≈ √(y/3)); m (u² − uv + v²) = u³ + v³ = 1/8 does not.
        const T m = choose(y >= 0.0, 0.125 / (u * u - u * v + v * v), u + v);
        t = choose(huge, t, 0.5 * (root(2.0 * m) + root(larger_of(T(0.0), root(2.0 / m) - 2.0 * m))));
    }
    const T t3 = t * t * t, x = t * t;
    const T pwr = M_PI * work_of_adhesion * radius;
    p.root = t;
    p.contact_radius = x * root(p.scale * radius); // a = x a_s, a_s = √(δ_s R)
    p.force = pwr * ((8.0 / 3.0) * t3 * t3 - 4.0 * t3);
    // dF/dδ = (dF/dt)/(dδ/dt) = π w R (16 t⁵ − 12 t²)/(δ_s (4t³ − 1)); it tends to −∞ where the curve ends
    // (4t³ = 1), so the denominator is kept ≥ 1e-9 there: the stiffness stays finite, the force is unaffected.
    p.stiffness = pwr * (16.0 * t3 * x - 12.0 * x) / (p.scale * larger_of(4.0 * t3 - 1.0, T(1e-9)));
    return p;
}

// Φ(u): the energy of the JKR correction F_JKR − F_Hertz on curvature R at overlap u, measured from the end of the
// curve (Φ(δ_f) = 0; dΦ/du = F_JKR − F_Hertz), for the JKR point p at u. In the units of jkr_point (derived from the
// parametric form: ∫F dδ = π w R δ_s ∫((8/3)t⁶ − 4t³)(4t³ − 1) dt, Hertz's (8/15)E*√R u^{5/2} = (16/15)π w R δ_s y^{5/2}):
//   Φ/(π w R δ_s) = G(t) − G(t_f) − (16/15) max(y, 0)^{5/2},   G(t) = (16/15)t¹⁰ − (8/3)t⁷ + t⁴,   G(t_f) = t_f/10,
// and for y ≥ 0, with ε = t^{−3} (y = t⁴(1 − ε)), the cancelling terms are taken together:
//   G(t) − (16/15)y^{5/2} = (16/15) t⁴ q(ε)/ε² + t⁴,   q(ε) = 1 − (1 − ε)^{5/2} − (5/2)ε,
// q/ε² by its binomial series below ε = 1/4. Large overlaps: Φ → −π w R (u + ...): the correction tends to −π w R.
// `wanted`: the lanes whose energy is used (the series runs until each of them has converged).
template <class T>
T jkr_correction_energy(double work_of_adhesion, T radius, const JkrPoint<T>& p, mask_t<T> wanted) {
    const T t = p.root, t4 = t * t * t * t;
    const double end = 0.1 * std::cbrt(0.25); // G(t_f), t_f³ = 1/4
    const mask_t<T> below_one = t < 1.0;
    T g = t4 * ((16.0 / 15.0) * t4 * t * t - (8.0 / 3.0) * t * t * t + 1.0);
    const mask_t<T> above = wanted & !below_one;
    if (any(above)) {
        const T eps = 1.0 / (t * t * t);
        const mask_t<T> series = above & (eps < 0.25);
        // q/ε² = −Σ_{k≥2} C(5/2, k) (−ε)^{k−2}, to k = 39. The terms shrink by more than 4 each (ε < 1/4, the
        // binomial ratio below 1), so once one is below 2⁻⁵⁵ |sum| — less than a quarter of the sum's last bit —
        // none of the rest can change the sum: stopping there (each lane at its own term) gives the bits of the
        // whole series.
        T term(1.875), sum(0.0), power(1.0); // C(5/2, 2) = 15/8
        mask_t<T> going = series;
        for (int k = 2; k < 40; ++k) {
            const T add = term * power;
            if (k > 2) going = going & !(absolute(add) < 0x1p-55 * absolute(sum));
            if (!some(going)) break;
            sum = choose(going, sum - add, sum);
            term = term * ((2.5 - k) / (k + 1.0));
            power = power * -eps;
        }
        T closed = eps;
        where_each(above & !series, [](double& e) {
            const double q = e >= 1.0 ? -1.5 : -std::expm1(2.5 * std::log1p(-e)) - 2.5 * e;
            e = q / (e * e);
        }, closed);
        const T q_over_eps2 = choose(series, sum, closed);
        g = choose(below_one, g, t4 * ((16.0 / 15.0) * q_over_eps2 + 1.0));
    }
    return M_PI * work_of_adhesion * radius * p.scale * (g - end);
}

// z0 of the Tabor number: the equilibrium separation of the two surfaces, an interatomic distance (≈ 0.3–0.5 nm);
// μ scales as 1/z0, so a user with another z0 rescales the reported μ by (0.4 nm)/z0.
constexpr double tabor_equilibrium_separation = 0.4e-9;

// Tabor's number μ = (R w²/(E*² z0³))^{1/3} (Tabor 1977): the neck's elastic height over the range of the surface
// forces.
inline double tabor_number(double effective_modulus, double work_of_adhesion, double radius) {
    const double z0 = tabor_equilibrium_separation;
    return std::cbrt(radius * work_of_adhesion * work_of_adhesion /
                     (effective_modulus * effective_modulus * (z0 * z0 * z0)));
}

struct Adhesion {
    static constexpr int state_size = 3;
    static constexpr std::array<const char*, 3> slot_names{"adhesion_attached", "adhesion_unloading_radius_m",
                                                           "adhesion_unloading_origin_m"};
    enum Slot { attached = 0, unloading_radius = 1, unloading_origin = 2 };
    // R_p in [1e-6, 1e6] R* and |δ_p| ≤ R*: far beyond any real flattening (thornton's R_p is about 2 R* at
    // 100 δ_y), and they keep every JKR number finite (a radius near the smallest double makes the JKR scales
    // underflow to 0/0); an update clamps to them (only a linear law with an extreme stiffness gets there).
    static constexpr double min_radius_ratio = 1e-6;
    static constexpr double max_radius_ratio = 1e6;

    // Lane-generic (T, and a State of T).
    template <class T, class State>
    static mask_t<T> state_valid(T effective_radius, const State& s, int offset) noexcept {
        const T flag = s[offset + attached], radius = s[offset + unloading_radius],
                origin = s[offset + unloading_origin];
        return ((flag == 0.0) | (flag == 1.0)) &
               ((radius == 0.0) | ((radius >= min_radius_ratio * effective_radius) &
                                   (radius <= max_radius_ratio * effective_radius))) &
               (absolute(origin) <= effective_radius);
    }
    template <class State>
    static std::string state_message(double effective_radius, const State& s, int offset) {
        return "adhesion state (adhesion_attached = " + format_value(s[offset + attached]) +
               ", adhesion_unloading_radius_m = " + format_value(s[offset + unloading_radius]) +
               ", adhesion_unloading_origin_m = " + format_value(s[offset + unloading_origin]) +
               "): attached must be 0 or 1, the radius 0 (never yielded) or in [1e-6, 1e6] * effective_radius = [" +
               format_value(min_radius_ratio * effective_radius) + ", " +
               format_value(max_radius_ratio * effective_radius) + "] m, |origin| <= effective_radius = " +
               format_value(effective_radius) + " m";
    }

    // The elastic curve (R_p, δ_p) through a point of the normal law's loading curve; R_p = 0 stands for R*.
    template <class T>
    struct Curve {
        T radius, origin;
    };
    template <class T>
    static mask_t<T> yielded(const LaneResponse<T>& r) {
        return (r.branch == T(branch_code(Branch::plastic))) & (r.force > 0.0) & (r.contact_radius > 0.0);
    }
    template <class T>
    static Curve<T> curve_through(double effective_modulus, const LaneResponse<T>& r, T overlap, T effective_radius) {
        Curve<T> c{T(0.0), T(0.0)};
        const mask_t<T> on = yielded(r);
        if (!any(on)) return c;
        const T a = r.contact_radius;
        const T radius = larger_of(smaller_of((4.0 / 3.0) * effective_modulus * a * (a / r.force) * a,
                                              max_radius_ratio * effective_radius),
                                   min_radius_ratio * effective_radius);
        const T origin = larger_of(-effective_radius, overlap - a * (a / radius));
        return Curve<T>{choose(on, radius, T(0.0)), choose(on, origin, T(0.0))};
    }

    // dR_p/dδ and du_m/dδ = 1 − dδ_p/dδ along the law's loading curve, by central differences of step h.
    template <class T>
    struct CurveRates {
        T radius, local;
    };
    template <class T, class Virgin>
    static CurveRates<T> curve_rates(double effective_modulus, T overlap, T effective_radius, T h, Virgin&& virgin) {
        const Curve<T> below = curve_through(effective_modulus, virgin(overlap - h), overlap - h, effective_radius);
        const Curve<T> above = curve_through(effective_modulus, virgin(overlap + h), overlap + h, effective_radius);
        const T radius_below = choose(below.radius > 0.0, below.radius, effective_radius);
        const T radius_above = choose(above.radius > 0.0, above.radius, effective_radius);
        return CurveRates<T>{(radius_above - radius_below) / (2.0 * h), 1.0 - (above.origin - below.origin) / (2.0 * h)};
    }

    // The branch of an adhesive contact: a law's "separated" (below its residual overlap) is unloading (yielded)
    // or elastic while adhesion holds it.
    template <class T>
    static T held_branch(T branch, T stored) {
        return choose(branch == T(branch_code(Branch::separated)),
                      choose(stored > 0.0, T(branch_code(Branch::unloading)), T(branch_code(Branch::elastic))), branch);
    }

    // `bare` is the normal law's response at `overlap`, after its own update; `virgin(δ)` is the law's response at δ
    // from a fresh state (its loading curve), read on the loading branch only; s: adhesion's three slots.
    // Lane-generic: with T = double the handle's and the scalar batch kernel's update, with a SIMD vector the
    // vector kernel's (the same bits).
    template <class T, class State, class Virgin>
    static LaneResponse<T> update_lanes(const EffectParameters& e, double effective_modulus, const LaneResponse<T>& bare,
                                        T overlap, T effective_radius, State& s, Virgin&& virgin) {
        const double w = e.work_of_adhesion;
        // A new maximum of a yielded contact moves the elastic curve; an elastic contact's curve is Hertz on R*.
        const mask_t<T> moving = yielded(bare);
        const mask_t<T> through = (bare.branch == T(branch_code(Branch::elastic))) | moving;
        if (any(through)) {
            const Curve<T> c = curve_through(effective_modulus, bare, overlap, effective_radius);
            s[unloading_radius] = choose(through, c.radius, s[unloading_radius]);
            s[unloading_origin] = choose(through, c.origin, s[unloading_origin]);
        }
        const T stored = s[unloading_radius];
        const T radius = choose(stored > 0.0, stored, effective_radius);
        const T local = overlap - s[unloading_origin];
        // The central differences need a step that moves the overlap: at subnormal overlaps 1e-6 δ rounds to 0
        // (0/0), and there the correction's energy is nothing anyway, so the curve is taken as not moving.
        const T h = 1e-6 * overlap;
        const mask_t<T> rated = moving & (h > 0.0) & (overlap - h < overlap) & (overlap + h > overlap);
        LaneResponse<T> out = bare;
        if (e.dmt) {
            // DMT on the contact's elastic curve (R, its origin at local = 0), see the head of this file.
            const mask_t<T> in_contact = local >= 0.0;
            s[attached] = choose(in_contact, T(1.0), T(0.0));
            if (!any(in_contact)) return bare;
            // Φ(u; R) = −2π w R u from the end of the curve (u = 0): its slope −2π w R is the pull on a fixed curve.
            T correction = -2.0 * M_PI * w * radius;
            if (any(rated)) {
                // Loading beyond yield: dΦ(u_m(δ); R_p(δ))/dδ = −2π w (R_p du_m/dδ + u_m dR_p/dδ).
                const CurveRates<T> rate = curve_rates(effective_modulus, overlap, effective_radius, h, virgin);
                correction = choose(rated, -2.0 * M_PI * w * (radius * rate.local + local * rate.radius), correction);
            }
            out.force = choose(in_contact, bare.force + correction, bare.force);
            // Hertz's on the curve: DMT does not deform the contact
            out.contact_radius = choose(in_contact, root(radius * local), bare.contact_radius);
            out.branch = choose(in_contact, held_branch(bare.branch, stored), bare.branch);
            return out;
        }
        const JkrPoint<T> jkr = jkr_point(effective_modulus, w, radius, local, !(s[attached] == 0.0));
        s[attached] = choose(jkr.in_contact, T(1.0), T(0.0));
        if (!any(jkr.in_contact)) return bare;
        const mask_t<T> positive = local > 0.0;
        const HertzTerms<T> hertz = hertz_terms(effective_modulus, radius, local);
        T correction = jkr.force - choose(positive, hertz.force, T(0.0));
        T correction_stiffness = jkr.stiffness - choose(positive, hertz.stiffness, T(0.0));
        if (any(rated)) {
            // Loading: the force is the derivative of the adhesive energy Φ(u_m(δ); R_p(δ)) of the curve through the
            // current maximum, dΦ/dδ = (F_JKR − F_Hertz) du_m/dδ + ∂Φ/∂R dR_p/dδ with ∂Φ/∂R = (4Φ − u F)/(3R)
            // (Φ = π w R δ_s φ(u/δ_s), δ_s ∝ R^{1/3}), the rates by central differences along the law's own
            // loading curve. So the work adhesion does on approach is exactly the energy of the curve the contact
            // unloads along: no closed cycle gains energy.
            const CurveRates<T> rate = curve_rates(effective_modulus, overlap, effective_radius, h, virgin);
            const T energy = jkr_correction_energy(w, radius, jkr, rated);
            correction = choose(rated,
                                correction * rate.local + (4.0 * energy - local * correction) / (3.0 * radius) * rate.radius,
                                correction);
            correction_stiffness = choose(rated, correction_stiffness * rate.local, correction_stiffness);
        }
        out.force = choose(jkr.in_contact, bare.force + correction, bare.force);
        out.stiffness = choose(jkr.in_contact, bare.stiffness + correction_stiffness, bare.stiffness);
        out.contact_radius = choose(jkr.in_contact, jkr.contact_radius, bare.contact_radius);
        out.branch = choose(jkr.in_contact, held_branch(bare.branch, stored), bare.branch);
        return out;
    }

    // The one-contact update (composite.hpp): the lane-generic update with T = double on the composite's state.
    template <class State, class Virgin>
    static NormalResponse update(const EffectParameters& e, double effective_modulus, const NormalResponse& bare,
                                 const ContactInput& in, State& s, int offset, Virgin&& virgin) {
        std::array<double, state_size> own{s[offset + attached], s[offset + unloading_radius], s[offset + unloading_origin]};
        const LaneResponse<double> r = update_lanes(
            e, effective_modulus, to_lanes(bare), in.overlap, in.effective_radius, own,
            [&](double overlap) { return to_lanes(virgin(overlap)); });
        for (int k = 0; k < state_size; ++k) s[offset + k] = own[k];
        return to_response(r);
    }
};

}  // namespace epcontact
