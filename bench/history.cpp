#include "history.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace epc_bench {

namespace {
constexpr double low = -2.0, high_start = 30.0, high_growth_per_step = 0.03; // delta_y units
constexpr double density = 7850.0;                                             // kg/m^3, steel
}  // namespace

std::int64_t window_steps_for(std::int64_t contacts, double budget_bytes) {
    const auto steps = static_cast<std::int64_t>(budget_bytes / (8.0 * static_cast<double>(contacts)));
    return std::clamp<std::int64_t>(steps, 8, 800);
}

OverlapHistory::OverlapHistory(const HistoryShape& shape) : shape_(shape) {
    const std::int64_t n = shape.contacts;
    radius_.resize(n);
    mass_.resize(n);
    angular_step_.resize(n);
    phase_.resize(n);
    std::mt19937_64 random(shape.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::int64_t i = 0; i < n; ++i) {
        const double sphere_radius = 0.5e-3 + 1.0e-3 * unit(random);
        const double sphere_mass = density * 4.0 / 3.0 * M_PI * std::pow(sphere_radius, 3);
        radius_[i] = 0.5 * sphere_radius; // two equal spheres: R* = R/2, m* = m/2
        mass_[i] = 0.5 * sphere_mass;
        const double period = shape.mean_period_steps * (0.7 + 0.6 * unit(random));
        angular_step_[i] = 2.0 * M_PI / period;
        phase_[i] = 2.0 * M_PI * unit(random);
    }
    window_.resize(static_cast<std::size_t>(n * shape.window_steps));
    for (std::int64_t t = 0; t < shape.window_steps; ++t) compute(shape.warmup_steps + t, window_.data() + t * n);
}

double OverlapHistory::overlap(std::int64_t i, std::int64_t step) const {
    const double high = high_start + high_growth_per_step * static_cast<double>(step);
    const double mid = 0.5 * (high + low), half = 0.5 * (high - low);
    return yield_overlap(i) * (mid + half * std::sin(angular_step_[i] * static_cast<double>(step) + phase_[i]));
}

void OverlapHistory::compute(std::int64_t step, double* out) const {
    for (std::int64_t i = 0; i < shape_.contacts; ++i) out[i] = overlap(i, step);
}

void OverlapHistory::compute_rate(std::int64_t step, double* rate) const {
    for (std::int64_t i = 0; i < shape_.contacts; ++i)
        rate[i] = (overlap(i, step) - overlap(i, step - 1)) / shape_.time_step;
}

}  // namespace epc_bench
