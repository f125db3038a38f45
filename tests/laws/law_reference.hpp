// Independent reference formulas for the comparison-set laws, written from docs/physics.md and
// the law headers' stated choices — not from core/ (no core header is included; only the public C header).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "epcontact/epcontact.h"

namespace lawref {

// ---- pair properties (docs/physics.md "Conventions", "Yield") ----
struct Body {
    double E, nu, sy;
};
struct Pair {
    Body b1;
    bool flat;
    Body b2; // ignored for a flat
};
inline double yield_factor(double nu) { return 1.295 * std::exp(0.736 * nu); }
inline double effective_modulus(const Pair& p) {
    double c = (1 - p.b1.nu * p.b1.nu) / p.b1.E;
    if (!p.flat) c += (1 - p.b2.nu * p.b2.nu) / p.b2.E;
    return 1 / c;
}
inline double yield_pressure(const Pair& p) {
    const double p1 = yield_factor(p.b1.nu) * p.b1.sy;
    if (p.flat) return p1;
    const double p2 = yield_factor(p.b2.nu) * p.b2.sy;
    return p1 < p2 ? p1 : p2;
}
inline Pair steel_on_flat() { return Pair{{210e9, 0.3, 1e9}, true, {0, 0, 0}}; }
inline Pair identical(const Body& b) { return Pair{b, false, b}; }

// ---- Hertz and yield ----
inline double hertz_force(double Es, double R, double d) { return d > 0 ? 4.0 / 3.0 * Es * std::sqrt(R) * std::pow(d, 1.5) : 0.0; }
inline double yield_overlap(double Es, double py, double R) { return R * std::pow(M_PI * py / (2 * Es), 2); }

// ---- Jackson & Green (2005), for a deformable sphere (radius R, E' = E/(1−ν²), σ_y, C) on a rigid flat ----
struct JacksonGreenSphere {
    double R, Ep, sy, C;
    double critical() const { return std::pow(M_PI * C * sy / (2 * Ep), 2) * R; }                 // ω_c
    double critical_force() const { return 4.0 / 3.0 * std::pow(R / Ep, 2) * std::pow(C * M_PI * sy / 2, 3); } // P_c
    double B() const { return 0.14 * std::exp(23 * sy / Ep); }
    double contact_radius(double w) const { return std::sqrt(R * w) * std::pow(w / critical() / 1.9, B() / 2); }
    // P/P_c at ω* = ω/ω_c (the x ≥ 1.9 formula, H_G of JG 2005)
    double fit(double ws) const {
        const double a_over_R = contact_radius(ws * critical()) / R;
        const double HG_over_sy = 2.84 * (1 - std::exp(-0.82 * std::pow(a_over_R, -0.7)));
        return std::exp(-0.25 * std::pow(ws, 5.0 / 12)) * std::pow(ws, 1.5) +
               4 * HG_over_sy / C * (1 - std::exp(-std::pow(ws, 5.0 / 9) / 25)) * ws;
    }
};
// Jackson, Chusoipin & Green (2005) residual interference.
inline double jcg_residual(double dmax, double dc) {
    return 1.02 * dmax * (1 - std::pow((dmax + 5.9 * dc) / (6.9 * dc), -0.54));
}
// Etsion, Kligerman & Kadin (2005).
inline double ekk_residual_ratio(double x) { return (1 - std::pow(x, -0.28)) * (1 - std::pow(x, -0.69)); }
inline double ekk_exponent(double x) { return 1.5 * std::pow(x, -0.0331); }

// ---- a handle-level view of the library ----
struct LawDeleter {
    void operator()(epc_law* law) const { epc_law_destroy(&law); }
};
struct ContactDeleter {
    void operator()(epc_contact* c) const { epc_contact_destroy(&c); }
};
using LawPtr = std::unique_ptr<epc_law, LawDeleter>;
using ContactPtr = std::unique_ptr<epc_contact, ContactDeleter>;

epc_law_config config(int32_t law, const Pair& pair, const std::vector<double>& parameters = {});
// Creates the law or fails the test.
LawPtr make_law(int32_t law, const Pair& pair, const std::vector<double>& parameters = {});
// The status of epc_law_create (for bad-input tests); destroys the law if one was made.
int32_t create_status(int32_t law, const Pair& pair, const std::vector<double>& parameters);
ContactPtr make_contact(const epc_law* law, double effective_radius, double effective_mass = 0.0);
epc_law_scales scales(const epc_law* law, double effective_radius);

struct Sample {
    double force = 0, stiffness = 0, radius = 0;
    int32_t branch = -1;
};
// One update (fails the test on an error status).
Sample update(epc_contact* c, double overlap);
double force_at(epc_contact* c, double overlap);
// The virgin loading curve at δ (a fresh contact each time).
Sample virgin(const epc_law* law, double effective_radius, double overlap);
std::vector<double> get_state(const epc_law* law, const epc_contact* c);
void set_state(epc_contact* c, const std::vector<double>& s);

inline double relative_jump(double a, double b) {
    const double scale = std::fmax(std::fabs(a), std::fabs(b));
    return scale > 0 ? std::fabs(a - b) / scale : 0.0;
}

}  // namespace lawref
