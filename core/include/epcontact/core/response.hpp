// What a normal law returns per update. Effects (damping, tangential friction) are built around these three
// numbers, so every normal law must provide them.
#pragma once

#include <cstdint>

namespace epcontact {

// Same numbers as the C ABI's EPC_BRANCH_*.
enum class Branch : std::int32_t { separated = 0, elastic = 1, plastic = 2, unloading = 3 };

struct NormalResponse {
    double force = 0.0;          // repulsive normal force, N, ≥ 0
    double stiffness = 0.0;      // tangent dF/dδ, N/m
    double contact_radius = 0.0; // current contact radius a, m
    Branch branch = Branch::separated;
};

}  // namespace epcontact
