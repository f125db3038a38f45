#include "epcontact/core/impact.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "epcontact/core/batch.hpp"
#include "epcontact/core/error.hpp"

namespace epcontact {

double hertz_contact_time(double effective_modulus, double effective_radius, double effective_mass,
                          double impact_velocity) {
    return 2.868 * std::pow(effective_mass * effective_mass /
                                (effective_radius * effective_modulus * effective_modulus * impact_velocity),
                            0.2);
}

namespace {

// t/2000 with t the shorter of the Hertz duration and the half period π √(m*/k) of the law's stiffness k at the
// Hertz maximum overlap: a law much stiffer than Hertz (a linear spring with a large stiffness) would otherwise be
// integrated beyond Verlet's stability limit, and a plastic law (softer) keeps the Hertz resolution.
template <class C, class Parameters>
double automatic_time_step(const AnyLaw& law, const Parameters& p, double radius, double mass, double velocity) {
    const double hertz_time = hertz_contact_time(p.pair.effective_modulus, radius, mass, velocity);
    double probe = std::pow(15.0 * mass * velocity * velocity / (16.0 * p.pair.effective_modulus * std::sqrt(radius)), 0.4);
    probe = std::min(probe, law.max_overlap_ratio * radius);
    typename C::State fresh{};
    ContactInput in;
    in.overlap = probe;
    in.effective_radius = radius;
    in.effective_mass = mass;
    in.normal = Vec3(0.0, 0.0, 1.0);
    const double stiffness = C::update(p, law.effect_parameters, in, fresh).normal.stiffness;
    const double spring_time = stiffness > 0.0 ? M_PI * std::sqrt(mass / stiffness) : hertz_time;
    return std::min(hertz_time, spring_time) / 2000.0;
}

}  // namespace

ImpactResult normal_impact(const AnyLaw& law, double effective_radius, double effective_mass,
                           double impact_velocity, double time_step, std::int64_t max_steps) {
    require_positive("effective_radius", effective_radius);
    require_positive("effective_mass", effective_mass);
    require_positive("impact_velocity", impact_velocity);
    if (time_step != 0.0) require_positive("time_step", time_step);

    return visit_composite(law, [&](auto composite, const auto& p) {
        using C = decltype(composite);
        ImpactResult result;
        result.time_step = time_step > 0.0 ? time_step
                                           : automatic_time_step<C>(law, p, effective_radius, effective_mass,
                                                                    impact_velocity);
        const double dt = result.time_step;
        typename C::State state{};
        ContactInput in;
        in.effective_radius = effective_radius;
        in.effective_mass = effective_mass;
        in.normal = Vec3(0.0, 0.0, 1.0);
        // δ is the overlap, u = dδ/dt the approach velocity; m* d²δ/dt² = −F(δ).
        double overlap = 0.0, velocity = impact_velocity, force = 0.0;
        bool touched = false;
        for (std::int64_t step = 1; step <= max_steps; ++step) {
            const double half = velocity - 0.5 * dt * force / effective_mass;
            overlap += dt * half;
            check_contact_inputs(law, overlap, effective_radius, 0);
            // Damping sees the half-step velocity: the rate at which the overlap changed over this step.
            in.overlap = overlap;
            in.overlap_rate = half;
            const ContactOutput out = C::update(p, law.effect_parameters, in, state);
            force = out.normal.force;
            velocity = half - 0.5 * dt * force / effective_mass;
            const bool separated = out.normal.branch == Branch::separated;
            touched = touched || !separated;
            result.max_overlap = std::max(result.max_overlap, overlap);
            result.max_force = std::max(result.max_force, force);
            // The contact is over once the law says separated while the bodies move apart.
            if (touched && separated && velocity < 0.0) {
                result.steps = step;
                result.contact_time = step * dt;
                result.restitution = -velocity / impact_velocity;
                return result;
            }
        }
        fail(Status::no_convergence, "the impact at " + format_value(impact_velocity) + " m/s had not ended after " +
                                         std::to_string(max_steps) + " steps of " + format_value(dt) + " s");
    });
}

}  // namespace epcontact
