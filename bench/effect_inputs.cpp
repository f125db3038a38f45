#include "effect_inputs.hpp"

#include <cmath>
#include <random>

namespace epc_bench {

namespace {

struct Vec {
    double x, y, z;
};
Vec cross(Vec a, Vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec scaled(Vec a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double norm(Vec a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

Vec random_unit(std::mt19937_64& random) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (;;) {
        const Vec v{gauss(random), gauss(random), gauss(random)};
        const double length = norm(v);
        if (length > 1e-3) return scaled(v, 1.0 / length);
    }
}

// A random direction perpendicular to the unit vector n.
Vec random_tangent(Vec n, std::mt19937_64& random) {
    for (;;) {
        const Vec t = cross(n, random_unit(random));
        const double length = norm(t);
        if (length > 1e-3) return scaled(t, 1.0 / length);
    }
}

void store(std::vector<double>& out, std::int64_t i, Vec v) {
    out[3 * i] = v.x;
    out[3 * i + 1] = v.y;
    out[3 * i + 2] = v.z;
}

}  // namespace

EffectInputs::EffectInputs(const OverlapHistory& history, bool with_rates) : contacts_(history.contacts()) {
    const std::int64_t n = contacts_;
    normal_.resize(3 * n);
    slip_.resize(3 * n);
    minus_slip_.resize(3 * n);
    roll_.resize(3 * n);
    minus_roll_.resize(3 * n);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::int64_t i = 0; i < n; ++i) {
        const Vec normal = random_unit(random);
        const Vec slip = scaled(random_tangent(normal, random), 0.05 * history.yield_overlap(i) * unit(random));
        const Vec roll = scaled(random_tangent(normal, random), 0.02 * unit(random));
        store(normal_, i, normal);
        store(slip_, i, slip);
        store(minus_slip_, i, scaled(slip, -1.0));
        store(roll_, i, roll);
        store(minus_roll_, i, scaled(roll, -1.0));
    }
    if (with_rates) {
        rates_.resize(static_cast<std::size_t>(n * history.window_steps()));
        for (std::int64_t t = 0; t < history.window_steps(); ++t)
            history.compute_rate(history.warmup_steps() + t, rates_.data() + t * n);
    }
}

}  // namespace epc_bench
