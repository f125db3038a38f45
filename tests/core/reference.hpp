// Independent reference formulas for the tests, written from docs/physics.md, not from core/.
// They share no code with the library on purpose.
#pragma once

#include <cmath>
#include <memory>

#include "epcontact/epcontact.h"

namespace ref {

struct Pair {
    double E1, nu1, sy1;   // sphere 1
    bool flat;             // second body a rigid flat
    double E2, nu2, sy2;   // sphere 2 (if not flat)
    double effective_modulus() const {
        const double c = (1 - nu1 * nu1) / E1 + (flat ? 0.0 : (1 - nu2 * nu2) / E2);
        return 1 / c;
    }
    double yield_pressure() const {
        const double p1 = 1.295 * std::exp(0.736 * nu1) * sy1;
        if (flat) return p1;
        const double p2 = 1.295 * std::exp(0.736 * nu2) * sy2;
        return p1 < p2 ? p1 : p2;
    }
};

inline Pair steel_on_flat() { return Pair{210e9, 0.3, 1.0e9, true, 0, 0, 0}; }

// Hertz: F = (4/3) E* √R* δ^{3/2}.
inline double hertz_force(double Es, double R, double d) { return d > 0 ? 4.0 / 3.0 * Es * std::sqrt(R) * std::pow(d, 1.5) : 0.0; }
// Eq. 2 of Rathbone et al. (2015).
inline double yield_overlap(double Es, double py, double R) { return R * std::pow(M_PI * py / (2 * Es), 2); }
// Thornton virgin loading.
inline double thornton_loading(double Es, double py, double R, double d) {
    const double dy = yield_overlap(Es, py, R);
    if (d <= dy) return hertz_force(Es, R, d);
    return hertz_force(Es, R, dy) + M_PI * py * R * (d - dy);
}
// Thornton's residual overlap after unloading from (δ_max, F_max), docs/physics.md "thornton".
inline double thornton_residual_overlap(double Es, double R, double dmax, double fmax) {
    const double k = 4.0 / 3.0 * Es * std::sqrt(R);
    const double r_un = R * k * std::pow(dmax, 1.5) / fmax;
    const double k_un = 4.0 / 3.0 * Es * std::sqrt(r_un);
    return dmax - std::pow(fmax / k_un, 2.0 / 3.0);
}

epc_law_config config(int32_t law, const Pair& pair);

struct LawDeleter {
    void operator()(epc_law* law) const { epc_law_destroy(&law); }
};
struct ContactDeleter {
    void operator()(epc_contact* c) const { epc_contact_destroy(&c); }
};
using LawPtr = std::unique_ptr<epc_law, LawDeleter>;
using ContactPtr = std::unique_ptr<epc_contact, ContactDeleter>;

LawPtr make_law(int32_t law, const Pair& pair);
LawPtr make_law(const epc_law_config& c);  // null (and a failed expectation) if the config is refused
ContactPtr make_contact(const epc_law* law, double effective_radius, double effective_mass = 0.0);
// Updates and returns the force; fails the test on an error status.
double force_at(epc_contact* contact, double overlap);

}  // namespace ref
