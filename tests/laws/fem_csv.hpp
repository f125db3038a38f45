// The FEM curves of core/calibration/fem_data as the C++ tests read them: `# key: value` header lines, then
// overlap_m,force_N,phase,cycle[,...] rows in the order the FEM applied them (core/calibration/README.md).
// One reader for every suite that compares a law with the FEM (tests/laws, tests/dem).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace epc_test {

struct FemPoint {
    double overlap, force;  // m, N
    std::string phase;      // loading (virgin curve), unloading, reloading
    int cycle;              // unloadings started so far
};

struct FemCase {
    std::map<std::string, std::string> header;
    std::vector<FemPoint> points;
    double number(const std::string& key) const { return std::stod(header.at(key)); }
};

// Reads `file` from EPC_FEM_DATA_DIR; a missing or unreadable file fails the calling test (and returns no rows).
FemCase read_fem_case(const std::string& file);
// The same from another folder (core/calibration/fem_hemisphere: EPC_FEM_HEMISPHERE_DIR).
FemCase read_fem_case(const std::string& folder, const std::string& file);

// δ_res of one FEM unloading, its points in the FEM's order (overlap decreasing), by the method of
// core/calibration/fem_data_io.residual_from_tail: forces below 1e-6 F_max count as zero (the contact's numerical
// zero); the contact opens at the first zero-force point, and a positive force after it is a residue of bodies
// already apart, not the curve; through the three loaded points of least overlap d1 < d2 < d3, F ∝ (d − δ_res)^n
// (the force near δ_res behaves so with n ≈ 1.3–1.5: a straight line would be biased by up to 3–4 % at 5 δ_y),
// n from their local slope (iterated, clipped to [1, 1.6]) and δ_res from the two lowest, bracketed below by the
// opening point. NaN for a partial unloading, whose force never reaches zero.
double fem_residual_overlap(const std::vector<FemPoint>& unloading);

}  // namespace epc_test
