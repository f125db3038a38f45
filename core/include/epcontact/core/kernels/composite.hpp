// A normal law with the effects chosen at law creation, as one type: Composite<Law, Effects, RollingModel>.
// Every `if constexpr` below removes an effect the law was not created with, so a bare law's update compiles to
// exactly Law::update, and its state holds exactly the law's slots. Slot layout: the normal law's slots, then the
// tangential spring's, then the rolling spring's, then adhesion's.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include "epcontact/core/effects/adhesion.hpp"
#include "epcontact/core/effects/damping.hpp"
#include "epcontact/core/error.hpp"
#include "epcontact/core/kernels/lanes.hpp"
#include "epcontact/core/effects/effects.hpp"
#include "epcontact/core/response.hpp"
#include "epcontact/core/effects/rolling.hpp"
#include "epcontact/core/effects/tangential.hpp"
#include "epcontact/core/state_layout.hpp"

namespace epcontact {

struct ContactOutput {
    NormalResponse normal; // normal.force is the total normal force (with damping)
    Vec3 tangential_force = Vec3::Zero();
    Vec3 rolling_torque = Vec3::Zero();
};

// An effect's state slot, lane-generic: finite and at most 1e300 in magnitude (state_rules says why).
template <class T>
mask_t<T> effect_slot_valid(T value) {
    return absolute(value) <= 1e300;
}

template <class Law, std::int32_t Effects, std::int32_t Rolling>
struct Composite {
    static constexpr bool has_damping = (Effects & damping) != 0;
    static constexpr bool has_tangential = (Effects & tangential) != 0;
    static constexpr bool has_rolling = (Effects & rolling) != 0;
    static constexpr bool has_adhesion = (Effects & adhesion) != 0;
    using RollingPart = RollingResistance<Rolling>;
    static constexpr int tangential_offset = Law::state_size;
    static constexpr int rolling_offset = tangential_offset + (has_tangential ? TangentialSpring::state_size : 0);
    static constexpr int adhesion_offset = rolling_offset + (has_rolling ? RollingPart::state_size : 0);
    static constexpr int state_size = adhesion_offset + (has_adhesion ? Adhesion::state_size : 0);
    using State = std::array<double, state_size>;
    using NormalState = typename Law::State;
    // state_layout.hpp: 1 plus the layout revisions of the parts whose slots this state holds.
    static constexpr int state_layout_version =
        1 + state_layout_revisions<Law> + (has_tangential ? state_layout_revisions<TangentialSpring> : 0) +
        (has_rolling ? state_layout_revisions<RollingPart> : 0) + (has_adhesion ? state_layout_revisions<Adhesion> : 0);

    static_assert(has_rolling || Rolling == rolling_none, "a rolling model without the rolling effect");

    // The state's rules, each written once: check(valid, message) is called for every rule in order of precedence,
    // `message` (which builds the invalid_state text) only ever from check_state, after the fast test failed.
    template <class Check>
    static bool state_rules(const typename Law::Parameters& p, double radius, const State& s, Check&& check) {
        bool valid = true;
        if constexpr (Law::state_size > 0) {
            NormalState normal{};
            for (int k = 0; k < Law::state_size; ++k) normal[k] = s[k];
            valid &= check(Law::state_valid(p, radius, normal), [&] {
                return std::string(Law::name) + " state " + Law::state_message(p, radius, normal);
            });
        }
        // Finite and at most 1e300 in magnitude: updates never store more (the Coulomb and rolling caps bound them by
        // μ F_n and μ_r R* F_n), and rotating or capping a stored vector below that cannot overflow (stable norms).
        for (int k = Law::state_size; k < state_size; ++k)
            valid &= check(effect_slot_valid(s[k]), [&] {
                return "state slot " + std::to_string(k) + " (" + slot_name(k) + ") = " + format_value(s[k]) +
                       ": effect state must be finite, |value| <= 1e300";
            });
        if constexpr (has_tangential)
            valid &= check(TangentialSpring::previous_radius_valid(s[tangential_offset + 3]), [&] {
                return "previous_contact_radius_m = " + format_value(s[tangential_offset + 3]) + ": must be >= 0";
            });
        if constexpr (has_adhesion)
            valid &= check(Adhesion::state_valid(radius, s, adhesion_offset),
                           [&] { return Adhesion::state_message(radius, s, adhesion_offset); });
        return valid;
    }

    // The fast test for the batch's branch-free validation pass: no message is built.
    static bool state_valid(const typename Law::Parameters& p, double radius, const State& s) noexcept {
        return state_rules(p, radius, s, [](bool valid, auto&&) { return valid; });
    }

    // Throws invalid_state with the message of the first rule the state breaks.
    static void check_state(const typename Law::Parameters& p, double radius, const State& s) {
        state_rules(p, radius, s, [](bool valid, auto&& message) {
            if (!valid) fail(Status::invalid_state, message());
            return valid;
        });
    }

    EPC_SCALAR_INLINE static ContactOutput update(const typename Law::Parameters& p, const EffectParameters& e,
                                                  const ContactInput& in, State& s) {
        ContactOutput out;
        if constexpr (state_size == Law::state_size) {
            (void)e;
            out.normal = Law::update(p, in.effective_radius, in.overlap, s);
        } else {
            NormalState normal{};
            for (int k = 0; k < Law::state_size; ++k) normal[k] = s[k];
            out.normal = Law::update(p, in.effective_radius, in.overlap, normal);
            for (int k = 0; k < Law::state_size; ++k) s[k] = normal[k];
        }
        if constexpr (has_adhesion)
            out.normal = Adhesion::update(e, p.pair.effective_modulus, out.normal, in, s, adhesion_offset,
                                          [&](double overlap) {
                                              NormalState fresh{};
                                              return Law::update(p, in.effective_radius, overlap, fresh);
                                          });
        const NormalResponse elastic_plastic = out.normal;
        if constexpr (has_damping)
            out.normal.force = has_adhesion ? damped_adhesive_force(e, elastic_plastic, in)
                                            : damped_normal_force(e, elastic_plastic, in);
        if constexpr (has_tangential)
            out.tangential_force = TangentialSpring::update(e, elastic_plastic, out.normal.force, in, s, tangential_offset);
        if constexpr (has_rolling)
            out.rolling_torque = RollingPart::update(e, elastic_plastic, out.normal.force, in, s, rolling_offset);
        return out;
    }

    static const char* slot_name(int slot) {
        if (slot < Law::state_size) {
            if constexpr (Law::state_size > 0) return Law::slot_names[slot];
        } else if (has_tangential && slot < rolling_offset) {
            return TangentialSpring::slot_names[slot - tangential_offset];
        } else if (slot < adhesion_offset) {
            if constexpr (RollingPart::state_size > 0) return RollingPart::slot_names[slot - rolling_offset];
        } else if (has_adhesion) {
            return Adhesion::slot_names[slot - adhesion_offset];
        }
        return "";
    }

    static int swap_sign(int slot) {
        if (slot < Law::state_size) return +1;  // normal-law history is scalar
        if (has_tangential && slot < rolling_offset) return TangentialSpring::swap_signs[slot - tangential_offset];
        if (slot >= adhesion_offset) return +1; // adhesion's slots are scalars
        return -1;                             // rolling torque components
    }
};

// Calls f(Composite<Law, E, R>{}) for the effect combination (effects, rolling model) known at law creation.
template <class Law, class F>
decltype(auto) with_composite(std::int32_t effects, std::int32_t rolling_model, F&& f) {
    const bool roll = (effects & rolling) != 0;
    const std::int32_t model = roll ? rolling_model : rolling_none;
    auto pick = [&](auto e_tag) -> decltype(auto) {
        constexpr std::int32_t E = decltype(e_tag)::value;
        if constexpr ((E & rolling) != 0) {
            if (model == rolling_constant_torque) return f(Composite<Law, E, rolling_constant_torque>{});
            return f(Composite<Law, E, rolling_epsd>{});
        } else {
            return f(Composite<Law, E, rolling_none>{});
        }
    };
    // 16 combinations of the four effect bits, each its own specialised type.
    switch (effects & all_effects) {
        case 0: return pick(std::integral_constant<std::int32_t, 0>{});
        case 1: return pick(std::integral_constant<std::int32_t, 1>{});
        case 2: return pick(std::integral_constant<std::int32_t, 2>{});
        case 3: return pick(std::integral_constant<std::int32_t, 3>{});
        case 4: return pick(std::integral_constant<std::int32_t, 4>{});
        case 5: return pick(std::integral_constant<std::int32_t, 5>{});
        case 6: return pick(std::integral_constant<std::int32_t, 6>{});
        case 7: return pick(std::integral_constant<std::int32_t, 7>{});
        case 8: return pick(std::integral_constant<std::int32_t, 8>{});
        case 9: return pick(std::integral_constant<std::int32_t, 9>{});
        case 10: return pick(std::integral_constant<std::int32_t, 10>{});
        case 11: return pick(std::integral_constant<std::int32_t, 11>{});
        case 12: return pick(std::integral_constant<std::int32_t, 12>{});
        case 13: return pick(std::integral_constant<std::int32_t, 13>{});
        case 14: return pick(std::integral_constant<std::int32_t, 14>{});
        default: return pick(std::integral_constant<std::int32_t, 15>{});
    }
}

}  // namespace epcontact
