// Viscous normal damping from a restitution target, in the form LIGGGHTS, LAMMPS and Chrono share for Hertz
// (docs/physics.md, the damping effect):
//   β = ln e / √(ln² e + π²),  F_d = −2 √(5/6) β √(S_n m*) dδ/dt,
// with S_n the normal law's tangent stiffness dF/dδ (= 2 E* a for Hertz, the S_n of those codes). By default the
// dashpot may pull while the contact opens (as in those codes): the β(e) relation is calibrated that way, and a
// Hertz impact then returns with e. limit_damping clamps the total at 0 (LAMMPS `limit_damping`) and returns
// more energy than e says. Separated contacts (no elastic–plastic force) carry no damping force either way.
#pragma once

#include <cmath>

#include "epcontact/core/effects/effects.hpp"
#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/response.hpp"

namespace epcontact {

inline double damping_factor_from_restitution(double restitution) {
    const double log_e = std::log(restitution);
    const double beta = log_e / std::sqrt(log_e * log_e + M_PI * M_PI);
    return -2.0 * std::sqrt(5.0 / 6.0) * beta;
}

// Lane-generic (kernels/lanes.hpp): one contact with T = double, a vector of contacts in the vector batch kernel.
// force and stiffness are the normal law's. The clamp max(0, total) is a choose: the total is never NaN or −0 here
// (validated inputs; force > 0 and force + viscous rounds an exact cancellation to +0).
template <class T>
T damped_normal_force_lanes(const EffectParameters& e, T force, T stiffness, T effective_mass, T overlap_rate) {
    // √S √m rather than √(S m): the product of a huge stiffness and mass would overflow.
    const T viscous = e.damping_factor * root(stiffness) * root(effective_mass) * overlap_rate;
    const T total = force + viscous;
    return choose(force <= 0.0, T(0.0), e.limit_damping ? choose(total >= 0.0, total, T(0.0)) : total);
}

inline double damped_normal_force(const EffectParameters& e, const NormalResponse& normal, const ContactInput& in) {
    return damped_normal_force_lanes(e, normal.force, normal.stiffness, in.effective_mass, in.overlap_rate);
}

// With adhesion the force may pull: the dashpot acts while the contact exists (branch not separated), on the tangent
// stiffness where it is positive (beyond the largest JKR pull it is negative: no damping there), and
// limit_damping keeps the total no more tensile than the adhesive force itself (ours).
// Lane-generic; `branch` is the adhesive response's branch code.
template <class T>
T damped_adhesive_force_lanes(const EffectParameters& e, T force, T stiffness, T branch, T effective_mass,
                              T overlap_rate) {
    const T viscous = e.damping_factor * root(larger_of(stiffness, T(0.0))) * root(effective_mass) * overlap_rate;
    const T total = force + viscous;
    return choose(branch == T(branch_code(Branch::separated)), T(0.0),
                  e.limit_damping ? larger_of(smaller_of(force, T(0.0)), total) : total);
}

inline double damped_adhesive_force(const EffectParameters& e, const NormalResponse& normal, const ContactInput& in) {
    return damped_adhesive_force_lanes(e, normal.force, normal.stiffness, branch_code(normal.branch), in.effective_mass,
                                       in.overlap_rate);
}

}  // namespace epcontact
