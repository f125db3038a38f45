#include "epcontact/core/impact.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "epcontact/core/kernels/batch.hpp"
#include "epcontact/core/error.hpp"
#include "epcontact/core/input_bounds.hpp"

namespace epcontact {

double hertz_contact_time(double effective_modulus, double effective_radius, double effective_mass,
                          double impact_velocity) {
    // Factor by factor: m*², E*², R* v would under- or overflow at the ends of the bounds before the 1/5 power
    // (R* v underflows to 0 at v = 5e-324 m/s, which would make t_H, and so the relative step cap, infinite).
    return 2.868 * std::pow(effective_mass / effective_modulus, 0.4) * std::pow(effective_radius, -0.2) *
           std::pow(impact_velocity, -0.2);
}

double hertz_max_overlap(double effective_modulus, double effective_radius, double effective_mass,
                         double impact_velocity) {
    // Written so that v² cannot underflow.
    return std::pow(15.0 * effective_mass / (16.0 * effective_modulus * std::sqrt(effective_radius)), 0.4) *
           std::pow(impact_velocity, 0.8);
}

namespace {

// t/2000 with t the shorter of the Hertz duration and the half period π √(m*/k) of the law's stiffness k at the
// Hertz maximum overlap: a law much stiffer than Hertz (a linear spring with a large stiffness) would otherwise be
// integrated beyond Verlet's stability limit, and a plastic law (softer) keeps the Hertz resolution.
// The contact's time scales: `shorter` = min(t_H, π √(m*/k)) sets the automatic step, `longer` = max of the two
// (a law much softer than Hertz lasts that long) bounds how many steps an impact may take (see normal_impact).
struct TimeScales {
    double shorter, longer;
};

template <class C, class Parameters>
TimeScales time_scales(const AnyLaw& law, const Parameters& p, double radius, double mass, double velocity) {
    const double hertz_time = hertz_contact_time(p.pair.effective_modulus, radius, mass, velocity);
    const double probe =
        std::min(hertz_max_overlap(p.pair.effective_modulus, radius, mass, velocity), law.max_overlap_ratio * radius);
    typename C::State fresh{};
    ContactInput in;
    in.overlap = probe;
    in.effective_radius = radius;
    in.effective_mass = mass;
    in.normal = Vec3(0.0, 0.0, 1.0);
    const double stiffness = C::update(p, law.effect_parameters, in, fresh).normal.stiffness;
    double spring_time = stiffness > 0.0 ? M_PI * std::sqrt(mass / stiffness) : hertz_time;
    // A stiffness that underflowed at a denormal probe (v ~ 1e-320 m/s) says nothing about the contact: m*/k may
    // overflow, and the step cap must not become infinite.
    if (!std::isfinite(spring_time)) spring_time = hertz_time;
    double shorter = std::min(hertz_time, spring_time);
    // Adhesion pulls the bodies in to about its own overlap scale δ_s whatever the speed (from rest to y = δ/δ_s ≈ 1.3
    // under JKR, 1.5 under DMT, derived from their energies, effects/adhesion.hpp), where the contact is stiffer
    // than at a slow impact's Hertz overlap. The elastic stiffness at 2 δ_s, 2E*√(2 R* δ_s) = 4√2 π w R*/δ_s, is
    // JKR's there within 0.5 % and bounds a yielded law's: its half period bounds the step too. (The law's own
    // stiffness would part laws that are one curve below yield, hertz and thornton, by their steps.)
    if constexpr (C::has_adhesion) {
        const double well = 2.0 * jkr_overlap_scale(p.pair.effective_modulus, law.effect_parameters.work_of_adhesion,
                                                    radius);
        const double well_stiffness =
            2.0 * p.pair.effective_modulus * std::sqrt(radius * std::min(well, law.max_overlap_ratio * radius));
        const double well_time = M_PI * std::sqrt(mass / well_stiffness);
        if (std::isfinite(well_time)) shorter = std::min(shorter, well_time);
    }
    return TimeScales{shorter, std::max(hertz_time, spring_time)};
}

}  // namespace

ImpactResult normal_impact(const AnyLaw& law, double effective_radius, double effective_mass,
                           double impact_velocity, double time_step, std::int64_t max_steps) {
    require_positive("effective_radius", effective_radius);
    bounds::require_in_range("effective_radius", effective_radius, bounds::min_radius, bounds::max_radius, "m");
    require_positive("effective_mass", effective_mass);
    if (!(effective_mass <= bounds::max_mass))
        bounds::fail_range("effective_mass", effective_mass, 0.0, bounds::max_mass, "kg");
    require_positive("impact_velocity", impact_velocity);
    if (!(impact_velocity <= bounds::max_speed))
        bounds::fail_range("impact_velocity", impact_velocity, 0.0, bounds::max_speed, "m/s");
    if (time_step != 0.0) require_positive("time_step", time_step);

    // A head-on impact has no tangential or rolling motion. Those effects act after the normal force and never on
    // it (Composite::update, kernels/composite.hpp), so the impact runs each law with its normal effects alone
    // (damping, adhesion): the same normal force bit for bit, from 4 specialisations per law instead of 24.
    return visit_law(law, [&](auto tag, const auto& p) {
      return with_composite<decltype(tag)>(law.effects & (damping | adhesion), rolling_none, [&](auto composite) {
        using C = decltype(composite);
        ImpactResult result;
        const TimeScales scales = time_scales<C>(law, p, effective_radius, effective_mass, impact_velocity);
        // A step so fine that the contact would need more than max_steps_per_contact_time steps is
        // refused up front, rather than integrated for seconds (or minutes) before EPC_ERR_NO_CONVERGENCE.
        if (time_step > 0.0 && !(time_step * max_steps_per_contact_time >= scales.shorter))
            fail(Status::invalid_argument,
                 "time_step = " + format_value(time_step) + ": finer than contact time / " +
                     bounds::bound_text(max_steps_per_contact_time) + " = " +
                     format_value(scales.shorter / max_steps_per_contact_time) + " s (contact time " +
                     format_value(scales.shorter) + " s; 0 selects contact time / 2000)");
        result.time_step = time_step > 0.0 ? time_step : scales.shorter / 2000.0;
        const double dt = result.time_step;
        // An impact that has not ended after max_contact_times times the longer time scale will not end (an
        // overdamped dashpot, e -> 0, creeps back without separating; a force that underflows never pushes back;
        // adhesion may capture): it stops there, with EPC_ERR_NO_CONVERGENCE, in milliseconds at the automatic
        // step. max_steps bounds it absolutely (a law much softer than Hertz at a fine step).
        const double relative_cap = std::ceil(max_contact_times * scales.longer / dt);
        const std::int64_t step_cap =
            relative_cap < static_cast<double>(max_steps) ? std::max<std::int64_t>(static_cast<std::int64_t>(relative_cap), 1000)
                                                          : max_steps;
        ContactInput in;
        in.effective_radius = effective_radius;
        in.effective_mass = effective_mass;
        in.normal = Vec3(0.0, 0.0, 1.0);
        // δ is the overlap, u = dδ/dt the approach velocity; m* d²δ/dt² = −F(δ).
        struct Motion {
            double overlap = 0.0, velocity = 0.0, force = 0.0;
            bool separated = true;
            typename C::State state{};
        };
        Motion now;
        now.velocity = impact_velocity;
        // One velocity-Verlet step of length h.
        auto advance = [&](double h) {
            const double half = now.velocity - 0.5 * h * now.force / effective_mass;
            now.overlap += h * half;
            check_contact_inputs(law, now.overlap, effective_radius, 0);
            // Damping sees the half-step velocity: the rate at which the overlap changed over this step.
            in.overlap = now.overlap;
            in.overlap_rate = half;
            const ContactOutput out = C::update(p, law.effect_parameters, in, now.state);
            now.force = out.normal.force;
            now.velocity = half - 0.5 * h * now.force / effective_mass;
            now.separated = out.normal.branch == Branch::separated;
        };
        // Adhesion makes the force change faster than any fixed step resolves: it jumps where the contact forms and
        // where it ends (JKR's jump into contact, −(4/3) π w R* at δ = 0; DMT's −2π w R* at δ = 0; the neck's end,
        // −(5/6) π w R* at δ_f: effects/adhesion.hpp), a linear law's adhesive pull is steep just after first touch
        // (its R_p grows from 0), and a slow impact falls into the adhesive well at many times its own speed. Verlet
        // applies a jump up to a step early or late, an impulse error up to |ΔF| h: more than the whole momentum
        // m* v of a slow impact that adhesion dominates (such impacts rebounded with e > 1). So with adhesion a
        // step is taken again in halves while the force changes over it by more than 1e-5 m* v / h (the impulse of
        // the change below 1e-5 of the impact's momentum), and grows back by doubling, up to dt, once that change
        // is below a quarter of the bound (it scales as h² on a smooth force). Without adhesion every step is dt.
        const double impulse_tolerance = 1e-5 * effective_mass * impact_velocity;
        std::int64_t updates = 0;
        // Advances by up to `span` (less if the contact forms or ends within it: the caller's checks run there) and
        // returns the time advanced.
        double next_h = dt; // the refined step carries over from one span to the next
        auto step_over = [&](double span) {
            double h = std::min(next_h, span), done = 0.0;
            for (;;) {
                const Motion before = now;
                advance(h);
                if (++updates > max_steps)
                    fail(Status::no_convergence, "the impact at " + format_value(impact_velocity) +
                                                     " m/s needed more than " + std::to_string(max_steps) +
                                                     " updates (steps refined where the adhesive force changes fast)");
                if constexpr (C::has_adhesion) {
                    const double change = std::fabs(now.force - before.force) * h;
                    if (change > impulse_tolerance && h > 1e-15 * span) {
                        now = before;
                        h *= 0.5;
                        continue;
                    }
                    done += h;
                    if (change < 0.25 * impulse_tolerance) h *= 2.0;
                    next_h = std::min(h, span);
                    if (now.separated != before.separated || done >= span * (1.0 - 1e-12)) return done;
                    h = std::min(h, span - done);
                } else {
                    return span;
                }
            }
        };
        // The time is step·dt plus what the steps cut short at an event took less (none without adhesion).
        double shortfall = 0.0;
        bool touched = false, receding = false;
        for (std::int64_t step = 1; step <= step_cap; ++step) {
            shortfall += dt - step_over(dt);
            const double overlap = now.overlap, velocity = now.velocity, force = now.force;
            const bool separated = now.separated;
            touched = touched || !separated;
            result.max_overlap = std::max(result.max_overlap, overlap);
            result.max_force = std::max(result.max_force, force);
            // The contact is over once the law says separated while the bodies move apart.
            if (touched && separated && velocity < 0.0) {
                result.steps = updates;
                result.contact_time = step * dt - shortfall;
                result.restitution = -velocity / impact_velocity;
                return result;
            }
            // Adhesion can capture: bodies that were moving apart and approach again while still in contact are
            // stuck (e = 0; without damping they would oscillate in the adhesive well for ever).
            if constexpr (C::has_adhesion) {
                // Or they have come to rest in contact (a damped adhesive contact creeps into its equilibrium
                // without turning back): speed, and its change over one step, below 1e-6 of the impact speed.
                const bool at_rest = std::fabs(velocity) < 1e-6 * impact_velocity &&
                                     std::fabs(force) * dt < 1e-6 * impact_velocity * effective_mass;
                if (!separated && ((receding && velocity > 0.0) || at_rest)) {
                    result.steps = updates;
                    result.contact_time = step * dt - shortfall;
                    result.restitution = 0.0;
                    return result;
                }
                receding = receding || (!separated && velocity < 0.0);
            }
        }
        fail(Status::no_convergence, "the impact at " + format_value(impact_velocity) + " m/s had not ended after " +
                                         std::to_string(step_cap) + " steps of " + format_value(dt) + " s (" +
                                         format_value(step_cap * dt / scales.longer) + " contact times of " +
                                         format_value(scales.longer) + " s)");
      });
    });
}

}  // namespace epcontact
