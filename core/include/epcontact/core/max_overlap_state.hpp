// The one-slot history shared by the laws that remember only their maximum overlap (jackson_green, brake,
// kogut_etsion, walton_braun, luding): the acceptance test of a stored state, and its error message.
#pragma once

#include <cmath>
#include <string>

#include "epcontact/core/error.hpp"

namespace epcontact {

// Finite and >= 0 (written with & so the batch's validation pass stays branch-free).
inline bool max_overlap_valid(double max_overlap) noexcept {
    return std::isfinite(max_overlap) & (max_overlap >= 0.0);
}

[[noreturn, gnu::cold, gnu::noinline]] inline void fail_max_overlap_state(const char* law, double max_overlap) {
    fail(Status::invalid_state,
         std::string(law) + " state max_overlap_m = " + format_value(max_overlap) + ": must be finite and >= 0");
}

}  // namespace epcontact
