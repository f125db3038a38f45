// A normal impact of two bodies integrated with velocity Verlet: the reference DEM driver behind the CLI's
// `restitution`, the bindings and the tests.
#pragma once

#include <cstdint>

#include "epcontact/core/laws.hpp"

namespace epcontact {

struct ImpactResult {
    double restitution = 0.0;
    double max_overlap = 0.0;
    double max_force = 0.0;
    double contact_time = 0.0;
    double time_step = 0.0;
    std::int64_t steps = 0;
};

// Hertz contact duration t_H = 2.94 δ_max / v with δ_max = (15 m* v² / (16 E* √R*))^{2/5} (Johnson 1985, Sect. 11.4),
// i.e. t_H = 2.868 (m*² / (R* E*² v))^{1/5}. The automatic time step is min(t_H, π √(m*/k)) / 2000, with k the
// law's stiffness at the Hertz maximum overlap (so a law much stiffer than Hertz is still resolved).
// With adhesion the half period at the adhesive well's depth bounds it too, and the step adapts to the adhesive
// force's jumps (impact.cpp).
// Inputs: R*, m*, v within the magnitude bounds of input_bounds.hpp (v <= 1e6 m/s, m* <= 1e30 kg).
double hertz_contact_time(double effective_modulus, double effective_radius, double effective_mass,
                          double impact_velocity);
// The Hertz maximum overlap δ_max = (15 m* v² / (16 E* √R*))^{2/5} of the same impact (Johnson 1985, Sect. 11.4).
double hertz_max_overlap(double effective_modulus, double effective_radius, double effective_mass,
                         double impact_velocity);

// Step limits (no call may run for seconds). A given time step finer than contact time /
// max_steps_per_contact_time (the shorter time scale above) is refused with invalid_argument; an impact that has not
// ended after max_contact_times times the longer time scale (max(t_H, π √(m*/k))), or after max_steps steps, fails
// with no_convergence. At the automatic step that is 2e5 steps (milliseconds).
constexpr double max_steps_per_contact_time = 1e6;
constexpr double max_contact_times = 100.0;

// time_step = 0: automatic. Throws Error on invalid input or if the contact does not end within the limits above.
ImpactResult normal_impact(const AnyLaw& law, double effective_radius, double effective_mass,
                           double impact_velocity, double time_step, std::int64_t max_steps = 10000000);

}  // namespace epcontact
