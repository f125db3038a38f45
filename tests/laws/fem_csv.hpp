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

}  // namespace epc_test
