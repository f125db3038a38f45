// Batched evaluation over structure-of-arrays views of caller-owned memory. The kernel calls the very same
// Law::update as the per-contact handle, so both paths produce bit-identical forces and states.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "epcontact/core/error.hpp"
#include "epcontact/core/laws.hpp"
#include "epcontact/core/response.hpp"

namespace epcontact {

// The C ABI's epc_batch, without its struct_size.
struct BatchView {
    std::int64_t count = 0;
    const double* overlap = nullptr;
    std::int64_t overlap_stride = 1;
    const double* effective_radius = nullptr;
    std::int64_t effective_radius_stride = 1;
    const double* effective_mass = nullptr;
    std::int64_t effective_mass_stride = 1;
    double* state = nullptr;
    std::int64_t state_slot_stride = 0;
    std::int64_t state_contact_stride = 0;
    double* force = nullptr;
    std::int64_t force_stride = 1;
    double* stiffness = nullptr;
    std::int64_t stiffness_stride = 1;
    double* contact_radius = nullptr;
    std::int64_t contact_radius_stride = 1;
    std::int32_t* branch = nullptr;
    std::int64_t branch_stride = 1;
};

std::string indexed(const char* array, std::int64_t i);

// Checks one contact's inputs: overlap finite and within range, radius finite > 0. Used by both paths.
inline void check_contact_inputs(const AnyLaw& law, double overlap, double effective_radius, std::int64_t i) {
    if (!(std::isfinite(effective_radius) && effective_radius > 0.0))
        fail(Status::invalid_argument, indexed("effective_radius", i) + " = " + format_value(effective_radius) +
                                           ": must be finite and > 0");
    if (!std::isfinite(overlap))
        fail(Status::invalid_argument, indexed("overlap", i) + " = " + format_value(overlap) + ": must be finite");
    if (overlap > law.max_overlap_ratio * effective_radius)
        fail(Status::overlap_range, indexed("overlap", i) + " = " + format_value(overlap) +
                                        " m exceeds the law's range " + format_value(law.max_overlap_ratio) +
                                        " * effective_radius = " +
                                        format_value(law.max_overlap_ratio * effective_radius) + " m");
}

// Validates everything first: nothing is written unless every contact is valid.
template <class Law>
void validate_batch(const AnyLaw& law, const typename Law::Parameters& p, const BatchView& b) {
    typename Law::State s{};
    for (std::int64_t i = 0; i < b.count; ++i) {
        const double radius = b.effective_radius[i * b.effective_radius_stride];
        check_contact_inputs(law, b.overlap[i * b.overlap_stride], radius, i);
        for (int k = 0; k < Law::state_size; ++k)
            s[k] = b.state[k * b.state_slot_stride + i * b.state_contact_stride];
        try {
            Law::check_state(p, radius, s);
        } catch (const Error& e) {
            fail(e.status(), "contact " + std::to_string(i) + ": " + e.what());
        }
    }
}

template <class Law>
void run_batch(const typename Law::Parameters& p, const BatchView& b) noexcept {
    typename Law::State s{};
    for (std::int64_t i = 0; i < b.count; ++i) {
        for (int k = 0; k < Law::state_size; ++k) s[k] = b.state[k * b.state_slot_stride + i * b.state_contact_stride];
        const NormalResponse r =
            Law::update(p, b.effective_radius[i * b.effective_radius_stride], b.overlap[i * b.overlap_stride], s);
        for (int k = 0; k < Law::state_size; ++k) b.state[k * b.state_slot_stride + i * b.state_contact_stride] = s[k];
        b.force[i * b.force_stride] = r.force;
        if (b.stiffness) b.stiffness[i * b.stiffness_stride] = r.stiffness;
        if (b.contact_radius) b.contact_radius[i * b.contact_radius_stride] = r.contact_radius;
        if (b.branch) b.branch[i * b.branch_stride] = static_cast<std::int32_t>(r.branch);
    }
}

// Checks the view's shape (pointers, strides) and then the contacts; then evaluates.
void batch_update(const AnyLaw& law, const BatchView& batch);

}  // namespace epcontact
