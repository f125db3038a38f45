// Law-specific parameters (epc_law_config.parameters[0 .. parameter_count−1]) as the laws of the comparison set
// read them: a slot past parameter_count, or a slot holding 0, takes the law's documented default — the same
// convention as the config's yield_pressure_factor. So parameter_count = 0 gives every default, and a host can set
// parameter 1 without choosing parameter 0. Each law lists its parameters, defaults and ranges in its header.
#pragma once

#include <string>

#include "epcontact/core/error.hpp"
#include "epcontact/core/law_setup.hpp"

namespace epcontact {

// parameters[k], or `fallback` if k is past parameter_count or the value is 0.
inline double parameter_or(const LawSetup& setup, int k, double fallback) {
    return k < setup.parameter_count && setup.parameters[k] != 0.0 ? setup.parameters[k] : fallback;
}

// Throws invalid_argument: "<law>: parameters[k] (<name>) = <value>: <requirement>".
[[noreturn]] inline void fail_parameter(const char* law, int k, const char* name, double value,
                                        const std::string& requirement) {
    fail(Status::invalid_argument, std::string(law) + ": parameters[" + std::to_string(k) + "] (" + name +
                                       ") = " + format_value(value) + ": " + requirement);
}

// A model selector stored as a double: must be one of 0, 1, ..., count−1 exactly.
inline int model_choice(const LawSetup& setup, const char* law, int k, const char* name, int count,
                        const std::string& choices) {
    const double v = k < setup.parameter_count ? setup.parameters[k] : 0.0;
    for (int m = 0; m < count; ++m)
        if (v == static_cast<double>(m)) return m;
    fail_parameter(law, k, name, v, "must be " + choices);
}

}  // namespace epcontact
