// One contact with its own history: what the C ABI's epc_contact handle holds. The update runs the same
// Composite<Law, Effects, Rolling>::update as the batch (batch.hpp), on a copy of the stored state that is written
// back only if every check passed and the law returned, so a rejected call leaves the contact untouched.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

#include "epcontact/core/kernels/batch.hpp"
#include "epcontact/core/kernels/composite.hpp"
#include "epcontact/core/laws.hpp"
#include "epcontact/core/response.hpp"

namespace epcontact {

template <class... Laws>
constexpr int max_state_size_of(LawList<Laws...>) {
    return std::max({0, Laws::state_size...});
}
// The largest state: the largest law's slots plus every effect's.
constexpr int max_state_size = max_state_size_of(AllLaws{}) + TangentialSpring::state_size +
                               RollingResistance<rolling_epsd>::state_size + Adhesion::state_size;

class Contact {
    // Runs the law on make_input(Composite{}) (which checks what it builds) with a copy of the state, stores the
    // copy back and returns result(output). The input is built inside the dispatch, so that a bare law's update
    // materialises only the numbers it reads, and result() keeps only what the caller returns.
    template <class MakeInput, class Result>
    auto update_checked(MakeInput&& make_input, Result&& result) {
        return visit_composite(*law_, [&](auto composite, const auto& p) {
            return update_one(composite, p, make_input, result);
        });
    }
    // flatten (as the batch's run_batch, kernels/batch.hpp): the law's whole update is inlined here. The attributes
    // on the law's and the composite's update (EPC_SCALAR_INLINE) do not reach into a copy that is itself inlined,
    // so a law too large for GCC's own inlining (rathbone's update_lanes) was called out of line with its state
    // through memory: callgrind, instructions per epc_contact_update, rathbone 303 -> 283, jackson_green
    // 1328 -> 1178, walton_braun 201 -> 160, every law fewer.
    template <class C, class P, class MakeInput, class Result>
    EPC_FLATTEN auto update_one(C composite, const P& p, MakeInput& make_input, Result& result) {
        const ContactInput in = make_input(composite);
        typename C::State s{};
        std::copy_n(state_.begin(), C::state_size, s.begin());
        const ContactOutput r = C::update(p, law_->effect_parameters, in, s);
        std::copy_n(s.begin(), C::state_size, state_.begin());
        branch_ = r.normal.branch;
        return result(r);
    }

public:
    // Checks R* and m* (the magnitude bounds of input_bounds.hpp); `law` must outlive the contact.
    Contact(const AnyLaw& law, double effective_radius, double effective_mass);

    // The normal law alone: refused (unsupported) for a law created with effects whose inputs it lacks (adhesion
    // needs none).
    NormalResponse update(double overlap) {
        if (law_->effects & ~adhesion) fail_effects_need_inputs();
        check_contact_inputs(*law_, overlap, effective_radius_, 0);
        return update_checked(
            [&](auto) {
                ContactInput in;
                in.overlap = overlap;
                in.effective_radius = effective_radius_;
                return in;
            },
            [](const ContactOutput& r) { return r.normal; });
    }

    // With the effects' inputs; the contact's own R* and m* replace input.effective_radius and effective_mass.
    ContactOutput update(const ContactInput& input) {
        check_contact_inputs(*law_, input.overlap, effective_radius_, 0);
        return update_checked(
            [&](auto composite) {
                ContactInput in = input;
                in.effective_radius = effective_radius_;
                in.effective_mass = effective_mass_;
                check_effect_inputs<decltype(composite)>(in, 0);
                return in;
            },
            [](const ContactOutput& r) { return r; });
    }

    Branch branch() const noexcept { return branch_; }
    void reset() noexcept {
        state_.fill(0.0);
        branch_ = Branch::separated;
    }
    std::int64_t state_size() const noexcept { return state_size_; }
    // Copies the state out; capacity must hold state_size() doubles.
    void get_state(double* state, std::int64_t capacity) const;
    // Replaces the state after checking it as the batch checks a stored state (count must be state_size()).
    void set_state(const double* state, std::int64_t count);

private:
    [[noreturn]] void fail_effects_need_inputs() const;

    const AnyLaw* law_;
    double effective_radius_;
    double effective_mass_;
    std::int64_t state_size_;
    std::array<double, max_state_size> state_{};
    Branch branch_ = Branch::separated;
};

}  // namespace epcontact
