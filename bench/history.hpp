// Realistic overlap histories for the benchmarks: every contact oscillates, phase-shifted, between separation and
// deep plastic loading with a slowly growing amplitude, so one step of the contact list mixes loading, unloading,
// re-loading and separated contacts, in random order (as a DEM contact list does, branch prediction included).
//
//   delta_i(t) / delta_y,i = mid(t) + half(t) sin(2 pi (t / P_i + phi_i)),
//   between low = -2 and high(t) = 30 + 0.03 t (in units of the contact's yield overlap delta_y,i = ratio * R*_i),
//
// with per-contact period P_i uniform in [70, 130] steps and phase phi_i uniform in [0, 1). R*_i is uniform in
// [0.25, 0.75] mm (two equal steel spheres of radius 0.5 to 1.5 mm), m*_i from the density 7850 kg/m^3.
// Steps 0 .. warmup-1 are computed on the fly (they only bring every contact's history to a realistic state);
// the `window` steps after them are stored, and are what the timed loops read, so a step costs no arithmetic of
// the generator. Since the amplitude keeps growing, new maxima (plastic loading) keep happening in the window.
#pragma once

#include <cstdint>
#include <vector>

namespace epc_bench {

struct HistoryShape {
    std::int64_t contacts = 10000;
    std::int64_t window_steps = 64;
    std::int64_t warmup_steps = 150; // > the longest period: every contact has passed a peak before the window
    double mean_period_steps = 100.0;
    double yield_overlap_per_radius = 0.0; // delta_y / R*, from the library (catalogue.hpp)
    double time_step = 1e-7;               // s, only to turn overlap increments into rates for damping
    std::uint64_t seed = 20240521;
};

// Window length for a memory budget of `budget_bytes` of stored overlaps, clamped to [8, 800] steps.
std::int64_t window_steps_for(std::int64_t contacts, double budget_bytes);

class OverlapHistory {
  public:
    explicit OverlapHistory(const HistoryShape& shape);

    std::int64_t contacts() const { return shape_.contacts; }
    std::int64_t warmup_steps() const { return shape_.warmup_steps; }
    std::int64_t window_steps() const { return shape_.window_steps; }
    double time_step() const { return shape_.time_step; }
    const double* radius() const { return radius_.data(); } // R*, m
    const double* mass() const { return mass_.data(); }     // m*, kg
    double yield_overlap(std::int64_t i) const { return shape_.yield_overlap_per_radius * radius_[i]; }

    // Overlaps (m) of all contacts at absolute step `step` (0 .. warmup + window - 1), computed.
    void compute(std::int64_t step, double* overlap) const;
    // The stored overlaps of window step t (0 .. window - 1), i.e. absolute step warmup + t.
    const double* window(std::int64_t t) const { return window_.data() + t * shape_.contacts; }
    // Overlap rates d(delta)/dt (m/s) at absolute step `step`: the backward difference over one time step.
    void compute_rate(std::int64_t step, double* rate) const;

  private:
    double overlap(std::int64_t i, std::int64_t step) const;

    HistoryShape shape_;
    std::vector<double> radius_, mass_, angular_step_, phase_;
    std::vector<double> window_;
};

}  // namespace epc_bench
