#include "divider_floor.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace epc_bench {

// The counts, from each law's closed form (a square root or a division fewer would need a different formula):
//  - hertz: one square root, a = √(R* δ), which serves force, stiffness and contact radius (core hertz.hpp).
//  - rathbone: two square roots and one division. The virgin curve F = F_y s³ (1 + a t)/(1 + a t + b t²),
//    s = √(δ/δ_y), t = s − 1, needs √ and the division of its rational shape; the division by the per-contact
//    δ_y = (δ_y/R*) R* folds into that one, since with q = √(δ δ_y) the curve is
//    (F_y/δ_y²) q³ (δ_y + a e)/(δ_y² + a δ_y e + b e²), e = max(q − δ_y, 0). The unloading curve
//    u (A + B √u), u = δ − δ_res, needs a second √ of another argument. Both curves are needed at every step of a
//    contact that has unloaded once: re-loading rejoins the virgin curve where the two cross, and with 3 doubles
//    of state (δ_res, A, B) the crossing is found by comparing them (core rathbone.hpp). The library's kernel does
//    more (two divisions on the virgin curve, a square root in the validation of the stored maximum force).
std::optional<DividerWork> divider_work_of(const std::string& law) {
    if (law == "hertz") return DividerWork{1, 0};
    if (law == "rathbone") return DividerWork{2, 1};
    return std::nullopt;
}

DividerFloor::DividerFloor(DividerWork work, Traffic traffic, std::int64_t contacts, const double* radius)
    : work_(work), traffic_(traffic), contacts_(contacts), radius_(radius),
      state_(static_cast<std::size_t>(traffic.state * contacts), 0.0), force_(contacts, 0.0) {
    // The passes compiled below: Hertz's (1 square root, no state) and rathbone's (2, 1 division, 3 slots).
    const bool instantiated = (work.square_roots == 1 && work.divisions == 0 && traffic.state == 0) ||
                              (work.square_roots == 2 && work.divisions == 1 && traffic.state == 3);
    if (!instantiated)
        throw std::invalid_argument("divider floor: no pass for " + std::to_string(work.square_roots) +
                                    " square roots, " + std::to_string(work.divisions) + " divisions and " +
                                    std::to_string(traffic.state) + " state slots");
}

namespace {

// Scalar like the library's kernels: vectorising this loop (which its simplicity allows, unlike a law's) would
// measure a different machine.
#if defined(__clang__)
#define EPC_SCALAR_LOOP _Pragma("clang loop vectorize(disable) interleave(disable)")
#define EPC_SCALAR_FUNCTION
#else
#define EPC_SCALAR_LOOP
#define EPC_SCALAR_FUNCTION __attribute__((optimize("no-tree-vectorize")))
#endif

// Per contact: read the overlap, R* and the state, take `Roots` square roots of independent arguments (as a law's
// virgin and unloading curves are), divide `Divisions` times, write the force and the state.
template <int Roots, int Divisions, int Slots>
EPC_SCALAR_FUNCTION void floor_step(const double* overlap, const double* radius, double* state, double* force,
                                    std::int64_t n) {
    EPC_SCALAR_LOOP
    for (std::int64_t i = 0; i < n; ++i) {
        double x = overlap[i] * radius[i];
        for (int k = 0; k < Slots; ++k) x += state[k * n + i];
        double y = 0.0;
        for (int j = 0; j < Roots; ++j) y += std::sqrt(std::fabs(x) + static_cast<double>(j + 1));
        for (int j = 0; j < Divisions; ++j) y = 1.0 / (y + 1.0);
        force[i] = y;
        for (int k = 0; k < Slots; ++k) state[k * n + i] = 0.5 * state[k * n + i] + 1e-3 * y;
    }
}

}  // namespace

void DividerFloor::step(const double* overlap) {
    double* state = state_.data();
    double* force = force_.data();
    if (work_.square_roots == 1)
        floor_step<1, 0, 0>(overlap, radius_, state, force, contacts_);
    else
        floor_step<2, 1, 3>(overlap, radius_, state, force, contacts_);
    benchmark::DoNotOptimize(force);
    benchmark::ClobberMemory();
}

}  // namespace epc_bench
