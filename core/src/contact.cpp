#include "epcontact/core/kernels/contact.hpp"

#include <string>

#include "epcontact/core/input_bounds.hpp"

namespace epcontact {

Contact::Contact(const AnyLaw& law, double effective_radius, double effective_mass)
    : law_(&law), effective_radius_(effective_radius), effective_mass_(effective_mass) {
    require_positive("effective_radius", effective_radius);
    bounds::require_in_range("effective_radius", effective_radius, bounds::min_radius, bounds::max_radius, "m");
    require_non_negative("effective_mass", effective_mass);
    if (!(effective_mass <= bounds::max_mass))
        bounds::fail_range("effective_mass", effective_mass, 0.0, bounds::max_mass, "kg");
    state_size_ = visit_composite(law, [](auto composite, const auto&) { return std::int64_t{decltype(composite)::state_size}; });
}

void Contact::fail_effects_need_inputs() const {
    fail(Status::unsupported, "this law was created with effects " + std::to_string(law_->effects) +
                                  ": use epc_contact_update_effects, which takes their inputs");
}

void Contact::get_state(double* state, std::int64_t capacity) const {
    if (state_size_ > 0 && !state) fail(Status::null_pointer, "state is NULL");
    if (capacity < state_size_)
        fail(Status::capacity, "capacity = " + std::to_string(capacity) + ": the law keeps " +
                                   std::to_string(state_size_) + " doubles per contact");
    std::copy_n(state_.begin(), state_size_, state);
}

void Contact::set_state(const double* state, std::int64_t count) {
    if (count != state_size_)
        fail(Status::capacity, "count = " + std::to_string(count) + ": the law keeps " + std::to_string(state_size_) +
                                   " doubles per contact");
    if (count > 0 && !state) fail(Status::null_pointer, "state is NULL");
    visit_composite(*law_, [&](auto composite, const auto& p) {
        using C = decltype(composite);
        typename C::State s{};
        std::copy_n(state, C::state_size, s.begin());
        C::check_state(p, effective_radius_, s);
        std::copy_n(s.begin(), C::state_size, state_.begin());
    });
}

}  // namespace epcontact
