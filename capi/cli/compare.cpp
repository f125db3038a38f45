// `epcontact compare`: every law's force along one load–unload–reload path for the user's material, and each law's
// error against fem_table, our FEM interpolated to that material — what docs/physics.md ("Which law should I
// use?") measures on the held-out FEM, for the user's own material and path.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli.hpp"

namespace epcontact::cli {

namespace {

constexpr const char* reference_law = "fem_table";
// The material grid of the FEM behind fem_table's default table (table 2, docs/physics.md "fem_table"); outside it
// the table clamps.
constexpr double grid_min_e_over_sy = 30, grid_max_e_over_sy = 3000, grid_min_nu = 0.15, grid_max_nu = 0.45;

struct Column {
    std::string name;
    epc_law* law = nullptr;
    epc_contact* contact = nullptr;
    std::vector<double> force;
    ~Column() {
        epc_contact_destroy(&contact);
        epc_law_destroy(&law);
    }
};

void warn_outside_grid(const epc_material& m, const char* which) {
    if (!(m.yield_stress > 0)) return;
    const double ratio = m.youngs_modulus / m.yield_stress;
    if (ratio < grid_min_e_over_sy || ratio > grid_max_e_over_sy || m.poisson_ratio < grid_min_nu ||
        m.poisson_ratio > grid_max_nu)
        std::printf("# %s: E/sigma_y = %.4g, nu = %.4g is outside the FEM grid (E/sigma_y 30-3000, nu 0.15-0.45): "
                    "fem_table uses the grid's nearest edge there\n", which, ratio, m.poisson_ratio);
}

}  // namespace

void compare(const PairOptions& pair, const std::string& path_text, int points_per_segment) {
    if (points_per_segment < 1)
        throw UsageError("--points-per-segment " + std::to_string(points_per_segment) + ": must be >= 1");
    epc_law_config config = pair.config();
    const double radius = pair.effective_radius();
    // The path's δ_y is the reference law's (the project's p_y), so laws without a yield point walk it too.
    check(epc_law_from_name(reference_law, &config.law), "compare");
    const Law reference(config);
    epc_law_scales scales{};
    scales.struct_size = sizeof scales;
    check(epc_law_scales_get(reference.handle, radius, &scales), "scales");
    const std::vector<double> turning = parse_path(path_text, scales.yield_overlap);
    std::vector<double> overlaps{turning[0]};
    for (size_t s = 1; s < turning.size(); ++s)
        for (int k = 1; k <= points_per_segment; ++k)
            overlaps.push_back(k == points_per_segment ? turning[s]
                                                       : turning[s - 1] + (turning[s] - turning[s - 1]) * k / points_per_segment);

    warn_outside_grid(config.material1, "body 1");
    if (!pair.flat()) warn_outside_grid(config.material2, "body 2");
    std::vector<std::unique_ptr<Column>> columns;
    for (int32_t i = 0; i < epc_law_count(); ++i) {
        epc_law_info info{};
        info.struct_size = sizeof info;
        check(epc_law_info_get(i, &info), "laws");
        auto column = std::make_unique<Column>();
        column->name = info.name;
        config.law = info.law;
        if (epc_law_create(&config, &column->law) != EPC_OK) {  // e.g. far outside a fitted law's range
            std::printf("# %s: not available for this material: %s\n", info.name, epc_last_error());
            continue;
        }
        check(epc_contact_create(column->law, radius, 0.0, &column->contact), "contact");
        for (double overlap : overlaps) {
            double force = 0;
            check(epc_contact_update(column->contact, overlap, &force, nullptr, nullptr), "--path");
            column->force.push_back(force);
        }
        columns.push_back(std::move(column));
    }
    const auto ref = std::find_if(columns.begin(), columns.end(), [](const auto& c) { return c->name == reference_law; });
    if (ref == columns.end()) throw UsageError(std::string(reference_law) + " is not available for this material");
    const std::vector<double>& expected = (*ref)->force;
    const double peak = *std::max_element(expected.begin(), expected.end());
    if (!(peak > 0)) throw UsageError("--path \"" + path_text + "\": the path never loads the contact");

    std::printf("overlap_m");
    for (const auto& c : columns) std::printf(",%s_N", c->name.c_str());
    std::printf("\n");
    for (size_t p = 0; p < overlaps.size(); ++p) {
        std::printf("%.17g", overlaps[p]);
        for (const auto& c : columns) std::printf(",%.17g", c->force[p]);
        std::printf("\n");
    }
    std::printf("# error against fem_table along the path in %% of its largest force (%.6g N)\n", peak);
    std::printf("# law,rms_error_percent,max_error_percent\n");
    for (const auto& c : columns) {
        if (c->name == reference_law) continue;
        double sum = 0, worst = 0;
        for (size_t p = 0; p < overlaps.size(); ++p) {
            const double d = std::fabs(c->force[p] - expected[p]);
            sum += d * d;
            worst = std::max(worst, d);
        }
        std::printf("# %s,%.3f,%.3f\n", c->name.c_str(), 100 * std::sqrt(sum / overlaps.size()) / peak,
                    100 * worst / peak);
    }
}

}  // namespace epcontact::cli
