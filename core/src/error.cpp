#include "epcontact/core/error.hpp"

#include <cmath>
#include <cstdio>

namespace epcontact {

std::string format_value(double value) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

void fail(Status status, const std::string& message) { throw Error(status, message); }

void require_finite(const std::string& name, double value) {
    if (!std::isfinite(value)) fail(Status::invalid_argument, name + " = " + format_value(value) + ": must be finite");
}

void require_positive(const std::string& name, double value) {
    if (!(std::isfinite(value) && value > 0.0))
        fail(Status::invalid_argument, name + " = " + format_value(value) + ": must be finite and > 0");
}

void require_non_negative(const std::string& name, double value) {
    if (!(std::isfinite(value) && value >= 0.0))
        fail(Status::invalid_argument, name + " = " + format_value(value) + ": must be finite and >= 0");
}

}  // namespace epcontact
