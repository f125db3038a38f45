// What the opaque handles of the C ABI hold.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

#include "epcontact/core/composite.hpp"
#include "epcontact/core/laws.hpp"
#include "epcontact/core/response.hpp"

namespace epcontact::capi {

template <class... Laws>
constexpr int max_state_size_of(LawList<Laws...>) {
    return std::max({0, Laws::state_size...});
}
// The largest state: the largest law's slots plus every effect's.
constexpr int max_state_size = max_state_size_of(AllLaws{}) + TangentialSpring::state_size +
                               RollingResistance<rolling_epsd>::state_size;

}  // namespace epcontact::capi

struct epc_law {
    epcontact::AnyLaw law;
};

struct epc_contact {
    const epc_law* law = nullptr;
    double effective_radius = 0.0;
    double effective_mass = 0.0;
    std::int64_t state_size = 0;
    std::array<double, epcontact::capi::max_state_size> state{};
    epcontact::Branch branch = epcontact::Branch::separated;
};
