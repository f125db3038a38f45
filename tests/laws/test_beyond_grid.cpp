// The two FEM-fitted laws, rathbone and fem_table, beyond the FEM grid they were fitted to (whole-hemisphere grid:
// maxima up to 150–203 δ_y or δ/R = 0.1; truncated-region grid: 100 δ_y or δ/R = 0.02), at calibration 0 (the
// newest) and 1 (that of 0.1.0): a load–unload cycle to δ/R = 0.3 and one with a nested cycle past the grid give
// finite forces and create no energy, and the force is continuous across every edge where a law switches from its
// fitted data to its continuation. The edges, from the law headers (core/include/epcontact/core/laws/):
//   fem_table: the tangent beyond the table's last x (100 δ_y, table 1; 200 δ_y, table 2) and the unloading shape
//              held beyond the last x_m knot;
//   rathbone:  calibration 1 takes ρ and w from x_fit = clamp(0.03 R/δ_y, 2, 150) beyond it; calibration 2 holds
//              its size term beyond δ/R = 0.15 and ρ, w beyond x_h = clamp(0.15 R/δ_y, 2, 225).
// A jump there would be a force discontinuity at a fixed overlap for a DEM particle crossing it; the test brackets
// each edge by ±1e-7 relative and compares the change across it with the change just below it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "law_reference.hpp"

namespace {

struct Material {
    const char* name;
    double E, nu, sy;
};

// Inside the grid (E/σ_y 60 and 133, the held-out r60_nu22 and the die-compaction example's pellets), at its soft
// and hard ends (30, 3000) and far outside (10 and 1e4, ν 0.49 and 0.05).
const std::array<Material, 6> kMaterials{{{"E/sy 60 nu 0.22", 200e9, 0.22, 200e9 / 60},
                                          {"E/sy 133 nu 0.3", 8e9, 0.3, 60e6},
                                          {"E/sy 30 nu 0.3", 200e9, 0.3, 200e9 / 30},
                                          {"E/sy 3000 nu 0.3", 200e9, 0.3, 200e9 / 3000},
                                          {"E/sy 10 nu 0.49", 100e9, 0.49, 10e9},
                                          {"E/sy 1e4 nu 0.05", 200e9, 0.05, 200e9 / 1e4}}};

constexpr double kRadius = 1e-3;     // R* of a sphere on a rigid flat, m
constexpr double kTop = 0.3;         // δ/R of the cycles
constexpr int kStepsPerLeg = 20000;  // trapezoid steps per straight leg of the path

// Work ∫F dδ along legs between the turning points (δ/R), in kStepsPerLeg steps each; forces must be finite and
// non-negative. Returns {total work, work done on the contact while δ rises}.
std::array<double, 2> cycle_work(const epc_law* law, const std::vector<double>& turning, const std::string& at) {
    auto c = lawref::make_contact(law, kRadius);
    double work = 0, loading = 0, previous_f = 0;
    for (size_t leg = 1; leg < turning.size(); ++leg) {
        const double from = turning[leg - 1] * kRadius, to = turning[leg] * kRadius;
        for (int k = 1; k <= kStepsPerLeg; ++k) {
            const double d0 = from + (to - from) * (k - 1) / kStepsPerLeg, d1 = from + (to - from) * k / kStepsPerLeg;
            const lawref::Sample s = lawref::update(c.get(), d1);
            EXPECT_TRUE(std::isfinite(s.force) && std::isfinite(s.stiffness) && s.force >= 0)
                << at << ": force " << s.force << " N, stiffness " << s.stiffness << " at δ/R = " << d1 / kRadius;
            if (!std::isfinite(s.force)) return {NAN, NAN};
            const double dw = 0.5 * (s.force + previous_f) * (d1 - d0);
            work += dw;
            if (to > from) loading += dw;
            previous_f = s.force;
        }
    }
    return {work, loading};
}

std::vector<double> edges_over_dy(double radius_over_dy) {
    std::vector<double> x{100, 150, 200, 225};                     // δ/δ_y: table tops, x_fit and x_h caps
    for (double ratio : {0.03, 0.1, 0.15}) x.push_back(ratio * radius_over_dy);  // δ/R: x_fit, data end, hold
    return x;
}

// Runs body(law, at) for both laws at calibrations 0 and 1 on every material; `at` names the case.
template <class Body>
void for_each_law_and_material(Body&& body) {
    for (int32_t id : {EPC_LAW_RATHBONE, EPC_LAW_FEM_TABLE})
        for (double calibration : {0.0, 1.0})
            for (const Material& m : kMaterials) {
                const std::string at = std::string(id == EPC_LAW_RATHBONE ? "rathbone" : "fem_table") +
                                       " calibration " + std::to_string(int(calibration)) + ", " + m.name;
                auto law = lawref::make_law(id, lawref::Pair{{m.E, m.nu, m.sy}, true, {0, 0, 0}}, {calibration});
                ASSERT_NE(law, nullptr) << at;
                body(law.get(), at);
            }
}

}  // namespace

TEST(BeyondTheGrid, LoadUnloadTo03RCreatesNoEnergyAndGivesFiniteForces) {
    for_each_law_and_material([](const epc_law* law, const std::string& at) {
        ASSERT_GE(lawref::scales(law, kRadius).max_overlap, kTop * kRadius) << at;
        // One cycle 0 → 0.3 R → 0, and one with a nested cycle past the grid: 0 → 0.15 R → 0.05 R → 0.3 R
        // → 0.2 R → 0.3 R → 0.
        for (const std::vector<double>& path :
             {std::vector<double>{0, kTop, 0}, std::vector<double>{0, 0.15, 0.05, kTop, 0.2, kTop, 0}}) {
            const auto [work, loading] = cycle_work(law, path, at);
            ASSERT_TRUE(std::isfinite(work)) << at;
            EXPECT_GT(loading, 0.0) << at;
            // Closed cycle: the work returned on unloading is at most the work put in on loading (the
            // trapezoid's own error, ≈ (Δδ)² F''/12 per step, is below 1e-9 of it).
            EXPECT_GE(work, -1e-6 * loading) << at << ", " << path.size() - 1 << " legs: energy created";
        }
    });
}

TEST(BeyondTheGrid, ForceIsContinuousAtTheGridEdges) {
    // Continuity by comparison with the curve's own local change: for a continuous function the difference across
    // the edge (edge − h → edge + h) is at most a few times the difference over the equal interval just below it
    // (edge − 3h → edge − h); a kink (allowed) changes the slope by a bounded factor, a jump makes the ratio huge.
    constexpr double h = 1e-7, kRatio = 10;
    for_each_law_and_material([&](const epc_law* law, const std::string& at) {
        const double dy = lawref::scales(law, kRadius).yield_overlap;
        int unloadings_compared = 0;
        for (double x : edges_over_dy(kRadius / dy)) {
            const double edge = x * dy;
            if (x <= 2.0 || edge > kTop * kRadius) continue;
            const std::array<double, 3> d{edge * (1 - 3 * h), edge * (1 - h), edge * (1 + h)};
            // Virgin curve.
            std::array<double, 3> f{};
            for (int k = 0; k < 3; ++k) f[k] = lawref::virgin(law, kRadius, d[k]).force;
            EXPECT_GE(f[2], f[1]) << at << ", virgin curve at δ/δ_y = " << x;
            EXPECT_LE(std::fabs(f[2] - f[1]), kRatio * std::fabs(f[1] - f[0]) + 1e-12 * f[2])
                << at << ", virgin curve at δ/δ_y = " << x << ": " << f[0] << ", " << f[1] << ", " << f[2];
            // Unloading from a maximum at each of the three overlaps, to the same overlap just below them
            // (edge (1 − 1e-5): on the branch however large the residual overlap): the branch moves with its
            // turning point; a jump of ρ or of the branch's shape at the edge would move it far more.
            std::array<double, 3> u{};
            for (int k = 0; k < 3; ++k) {
                auto c = lawref::make_contact(law, kRadius);
                lawref::update(c.get(), d[k]);
                u[k] = lawref::update(c.get(), edge * (1 - 1e-5)).force;
                EXPECT_TRUE(std::isfinite(u[k]) && u[k] >= 0) << at;
            }
            EXPECT_LE(std::fabs(u[2] - u[1]), kRatio * std::fabs(u[1] - u[0]) + 1e-12 * f[2])
                << at << ", unloading from δ/δ_y = " << x << ": " << u[0] << ", " << u[1] << ", " << u[2];
            if (u[1] > 0) ++unloadings_compared;
        }
        EXPECT_GT(unloadings_compared, 0) << at << ": no edge where the unloading branch was compared";
    });
}
