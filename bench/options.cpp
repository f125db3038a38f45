#include "options.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace epc_bench {

namespace {

[[noreturn]] void usage(const std::string& argument, const char* why) {
    std::fprintf(stderr, "%s: %s (expected --epc_sizes=N[,N...] with N >= 1, --epc_history_mib=X with X > 0, or "
                 "--epc_law_parameter=NAME=VALUE)\n",
                 argument.c_str(), why);
    std::exit(2);
}

std::vector<std::int64_t> parse_sizes(const std::string& argument, const std::string& list) {
    std::vector<std::int64_t> sizes;
    std::stringstream items(list);
    std::string item;
    while (std::getline(items, item, ',')) {
        char* end = nullptr;
        const long long value = std::strtoll(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || value < 1) usage(argument, "not a positive integer");
        sizes.push_back(value);
    }
    if (sizes.empty()) usage(argument, "no size given");
    return sizes;
}

}  // namespace

Options parse_options(int& argc, char** argv, std::vector<std::int64_t> default_sizes) {
    Options options;
    options.sizes = std::move(default_sizes);
    int kept = 1;
    for (int k = 1; k < argc; ++k) {
        const std::string argument = argv[k];
        if (argument.rfind("--epc_sizes=", 0) == 0) {
            options.sizes = parse_sizes(argument, argument.substr(12));
        } else if (argument.rfind("--epc_history_mib=", 0) == 0) {
            char* end = nullptr;
            options.history_mib = std::strtod(argument.c_str() + 18, &end);
            if (*end != '\0' || !(options.history_mib > 0.0)) usage(argument, "not a positive number");
        } else if (argument.rfind("--epc_law_parameter=", 0) == 0) {
            const std::string item = argument.substr(20);
            const std::size_t eq = item.find('=');
            char* end = nullptr;
            const double value = eq == std::string::npos ? 0.0 : std::strtod(item.c_str() + eq + 1, &end);
            if (eq == std::string::npos || eq == 0 || end == item.c_str() + eq + 1 || *end != '\0')
                usage(argument, "not NAME=VALUE");
            options.law_parameters.emplace_back(item.substr(0, eq), value);
        } else if (argument.rfind("--epc_", 0) == 0) {
            usage(argument, "unknown option");
        } else {
            argv[kept++] = argv[k];
        }
    }
    argc = kept;
    argv[argc] = nullptr;
    return options;
}

}  // namespace epc_bench
