// What the vector batch kernel must give against the handle (docs/architecture.md, "The vector batch kernel"): the
// same bits for every law whose code uses only + − × ÷ √ and libm called per lane, and within 1e-14 relative for
// the laws whose fits take the vector exp, log and pow of kernels/lane_math.hpp where the handle takes glibc's.
//
// The relative error is taken on the contact's scale: the largest magnitude the handle gave for that quantity along
// the contact's path so far, not the value itself. Near the opening point the unloading force F_m s^n,
// s = (δ − δ_res)/(δ_m − δ_res), its stiffness and contact radius all tend to zero, and a few-ulp difference in
// δ_res (from the exp and log of the unloading shape) then moves them by an amount of order ε F_m (ε k_m, ε a_m):
// without bound relative to the vanishing value, of order ε relative to the maximum the contact reached when it was
// loaded to δ_m, an earlier step of the same path. That scale is what the dynamics sees (the force a time step
// resolves, the energy of the cycle).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "epcontact/epcontact.h"

namespace vector_bound {

// The laws whose vector path takes kernels/lane_math.hpp's exp, expm1, log and pow (their fits, junction blends and
// unloading shapes); the handle and the scalar batch take glibc's.
inline bool takes_vector_math(const std::string& law) { return law == "jackson_green" || law == "kogut_etsion"; }
inline bool takes_vector_math(int32_t law) { return law == EPC_LAW_JACKSON_GREEN || law == EPC_LAW_KOGUT_ETSION; }

// The stated bound: the force of the bare law (and with the tangential spring), the tangential force (on the
// Coulomb limit μ F of the contact's force scale) and the law's state.
constexpr double relative = 1e-14;
constexpr double force_bound = relative, tangential_force_bound = relative, state_bound = relative;
// What does not meet it, measured over tests/stress/test_vector_batch.cpp and bounded at a few times the largest
// difference seen, each for a stated reason:
//   - the stiffness and the contact radius near the opening point: k = n F/(δ − δ_res) ∝ s^{n−1} and
//     a = a_m √s, whose sensitivity to δ_res grows as s^{n−2} and s^{−1/2} when s → 0 (relative to k_m and a_m,
//     unlike the force's s^{n−1} ≤ 1); measured 1.44e-13 and 1.47e-14 (kogut_etsion), 7.9e-15 and 5.6e-15
//     (jackson_green);
//   - the force with damping, whose damping term ∝ √(k m*) carries that stiffness's difference; measured 2.63e-14
//     (kogut_etsion), 1.24e-14 (jackson_green);
//   - the effects' state slots (the tangential spring's stored force, built from those stiffnesses and radii);
//     measured 2.0e-14 (kogut_etsion) and 2.6e-14 (jackson_green) on each slot's own largest magnitude, before
//     the Coulomb limit's scale was taken as well (which can only lower them).
constexpr double stiffness_bound = 1e-12, contact_radius_bound = 1e-13, damped_force_bound = 1e-13,
                 effect_state_bound = 1e-13;
// The measurements of the force of the bare law and with the tangential spring (kogut_etsion 2.0e-15,
// jackson_green 1.1e-15), of the tangential force (4.9e-16) and of the law's state (0: the largest overlap is an
// input) are within the stated 1e-14. With adhesion (JKR, DMT) these laws take the scalar kernel
// (core/src/vector_batch.cpp declines them: the curve's square-root end turned their ulp into up to 2.3e-8): bit
// for bit, no bound.

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// |vector − handle| / max(|handle|, scale), 0 for equal bits (NaN, ±0 and ∞ must match exactly: +∞ otherwise).
inline double difference(double vector, double handle, double scale) {
    if (same_bits(vector, handle) || vector == handle) return 0.0;
    if (!std::isfinite(vector) || !std::isfinite(handle)) return INFINITY;
    const double denominator = std::max(std::fabs(handle), scale);
    return denominator > 0.0 ? std::fabs(vector - handle) / denominator : INFINITY;
}

}  // namespace vector_bound
