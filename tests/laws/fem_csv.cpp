#include "fem_csv.hpp"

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

}  // namespace epc_test
