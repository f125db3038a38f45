#include "fem_csv.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#ifndef EPC_FEM_DATA_DIR
#error "EPC_FEM_DATA_DIR must name core/calibration/fem_data"
#endif

namespace epc_test {

FemCase read_fem_case(const std::string& file) { return read_fem_case(EPC_FEM_DATA_DIR, file); }

FemCase read_fem_case(const std::string& folder, const std::string& file) {
    std::ifstream in(folder + "/" + file);
    EXPECT_TRUE(in.good()) << file;
    FemCase c;
    std::string line;
    bool columns = false;
    while (std::getline(in, line)) {
        if (line.rfind("# ", 0) == 0) {
            const size_t colon = line.find(':');
            if (colon != std::string::npos) c.header[line.substr(2, colon - 2)] = line.substr(colon + 2);
            continue;
        }
        if (!columns) {  // the column names
            columns = true;
            continue;
        }
        std::stringstream row(line);
        std::string overlap, force, phase, cycle;
        std::getline(row, overlap, ',');
        std::getline(row, force, ',');
        std::getline(row, phase, ',');
        std::getline(row, cycle, ',');
        c.points.push_back({std::stod(overlap), std::stod(force), phase, std::stoi(cycle)});
    }
    return c;
}

double fem_residual_overlap(const std::vector<FemPoint>& unloading) {
    double peak = 0;
    for (const FemPoint& p : unloading) peak = std::max(peak, p.force);
    std::vector<std::pair<double, double>> loaded;
    double opened = -HUGE_VAL;
    for (const FemPoint& p : unloading) {
        if (p.force > 1e-6 * peak) {
            loaded.push_back({p.overlap, p.force});
        } else {
            opened = p.overlap;
            break;
        }
    }
    if (opened == -HUGE_VAL || loaded.size() < 3) return NAN;
    std::sort(loaded.begin(), loaded.end());
    const auto [d1, F1] = loaded[0];
    const auto [d2, F2] = loaded[1];
    const auto [d3, F3] = loaded[2];
    auto through = [&](double n) {
        const double a1 = std::pow(F1, 1 / n), a2 = std::pow(F2, 1 / n);
        return d1 - a1 * (d2 - d1) / (a2 - a1);
    };
    double n = 1.3;
    for (int it = 0; it < 50; ++it) {
        const double dr = through(n);
        if (d3 - dr <= 0 || d2 - dr <= 0) break;
        const double next = std::clamp(std::log(F3 / F2) / std::log((d3 - dr) / (d2 - dr)), 1.0, 1.6);
        if (std::fabs(next - n) < 1e-6) break;
        n = next;
    }
    return std::max(through(n), opened);
}

}  // namespace epc_test
