// Tangential friction: Mindlin no-slip, incremental (docs/physics.md, the tangential effect; as in LIGGGHTS, LAMMPS,
// Kratos): ΔF_t = −k_t Δξ_t with k_t = 8 G* a, where a is the normal law's CURRENT contact radius (so an
// elastic–plastic contact is as stiff as its flattened patch), capped by Coulomb |F_t| ≤ μ F_n.
// Before each increment the stored force is
//   - rotated into the current tangent plane (projected, then rescaled to its old magnitude: rigid rotation of the
//     contact frame must not change the force), and
//   - scaled by a/a_prev when the contact shrinks (LAMMPS `mindlin_rescale`): a spring on a smaller patch holds
//     proportionally less force, so unloading can never leave more tangential force than the patch supports.
// State: the tangential force on body 1 (3 doubles, negated when the bodies swap) and a_prev (1 double).
#pragma once

#include <array>
#include <cmath>

#include "epcontact/core/effects/effects.hpp"
#include "epcontact/core/response.hpp"

namespace epcontact {

struct TangentialSpring {
    static constexpr int state_size = 4;
    static constexpr std::array<const char*, 4> slot_names{"tangential_force_x_N", "tangential_force_y_N",
                                                           "tangential_force_z_N", "previous_contact_radius_m"};
    static constexpr std::array<int, 4> swap_signs{-1, -1, -1, +1};

    // Rotates a stored vector into the plane normal to n, keeping its magnitude (rescaled: a stored rolling torque
    // (5e-18, 0, 1e300) N m with n = z has a projection 2e317 times smaller: a ratio of the two would overflow).
    static Vec3 into_tangent_plane(const Vec3& stored, const Vec3& n) {
        const Vec3 projected = stored - stored.dot(n) * n;
        const double old_norm = stored.stableNorm(), new_norm = projected.stableNorm();
        return new_norm > 0.0 ? rescaled(projected, new_norm, old_norm) : Vec3::Zero();
    }

    template <class State>
    static Vec3 update(const EffectParameters& e, const NormalResponse& normal, double normal_force,
                       const ContactInput& in, State& s, int offset) {
        Vec3 force(s[offset], s[offset + 1], s[offset + 2]);
        const double previous_radius = s[offset + 3];
        const double a = normal.contact_radius;
        if (normal_force <= 0.0 || a <= 0.0) {
            force.setZero();
        } else {
            force = into_tangent_plane(force, in.normal);
            if (a < previous_radius) force *= a / previous_radius;
            const Vec3 slip = in.tangential_increment - in.tangential_increment.dot(in.normal) * in.normal;
            force -= 8.0 * e.effective_shear_modulus * a * slip;
            // stableNorm: the squares of tiny (or huge) forces would underflow (overflow) and skip the Coulomb cap.
            const double limit = e.friction_coefficient * normal_force, magnitude = force.stableNorm();
            if (magnitude > limit) force = rescaled(force, magnitude, limit);
        }
        s[offset] = force.x();
        s[offset + 1] = force.y();
        s[offset + 2] = force.z();
        s[offset + 3] = normal_force > 0.0 ? a : 0.0;
        return force;
    }
};

}  // namespace epcontact
