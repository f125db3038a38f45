// Command-line options of the benchmark binaries that are not Google Benchmark's own (those keep their
// --benchmark_* names). Parsed and removed from argv before benchmark::Initialize.
//   --epc_sizes=10000,100000,1000000   contact counts (default: that list; the effects binary: 100000)
//   --epc_history_mib=64                memory for the stored overlap window (sets its length, 8 to 800 steps)
//   --epc_law_parameter=NAME=VALUE      (epc_bench_laws; repeatable) also time every law that declares parameter
//                                       NAME with it set to VALUE, as batch/<law>@NAME=VALUE/<contacts> (and handle/),
//                                       beside the default entries: two calibrations side by side in one run
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace epc_bench {

struct Options {
    std::vector<std::int64_t> sizes;
    double history_mib = 64.0;
    std::vector<std::pair<std::string, double>> law_parameters;
};

// Reads and removes the --epc_* options; exits with a message on a malformed one.
Options parse_options(int& argc, char** argv, std::vector<std::int64_t> default_sizes);

}  // namespace epc_bench
