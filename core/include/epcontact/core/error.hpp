// Errors of the core: a status code (the same numbers as the C ABI's EPC_ERR_*) and a message that names the
// offending parameter and its value. The core throws; the C ABI catches every exception at its boundary.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace epcontact {

enum class Status : std::int32_t {
    ok = 0,
    null_pointer = -1,
    struct_size = -2,
    invalid_argument = -3,
    unknown_law = -4,
    overlap_range = -5,
    invalid_state = -6,
    abi_version = -7,
    unsupported = -8,
    capacity = -9,
    out_of_memory = -10,
    no_convergence = -11,
    internal = -99,
};

class Error : public std::runtime_error {
public:
    Error(Status status, const std::string& message) : std::runtime_error(message), status_(status) {}
    Status status() const noexcept { return status_; }

private:
    Status status_;
};

// "1.2345678901234567e-05": round-trippable, so a message shows exactly the value that was rejected.
std::string format_value(double value);

[[noreturn]] void fail(Status status, const std::string& message);

// Checks used at law creation and at the boundaries; each names the parameter in its message.
void require_finite(const std::string& name, double value);
void require_positive(const std::string& name, double value);     // finite and > 0
void require_non_negative(const std::string& name, double value); // finite and >= 0

}  // namespace epcontact
