#include "path_walker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace stress {

namespace {
constexpr double switch_tolerance = 1e-9;   // relative force jump allowed at a branch switch
constexpr double monotone_tolerance = 1e-9; // relative force reversal allowed between two updates
}  // namespace

PathWalker::PathWalker(const epc_law* law, double effective_radius, std::string label)
    : law_(law), radius_(effective_radius), label_(std::move(label)) {
    EXPECT_EQ(epc_law_state_size(law, &state_size_), EPC_OK);
    contact_ = create_contact(law, effective_radius);
    scratch_ = create_contact(law, effective_radius);
    const epc_law_scales s = scales_of(law, effective_radius);
    force_scale_ = s.yield_force;
}

std::string PathWalker::where(double overlap) const {
    std::ostringstream o;
    o.precision(17);
    o << label_ << ", overlap " << overlap << " m (previous " << overlap_ << " m, force " << force_ << " N, branch "
      << branch_ << ")";
    return o.str();
}

PathWalker::Sample PathWalker::evaluate_from(const std::vector<double>& state, double overlap) {
    Sample s{-1, -1, -1, -1};
    EXPECT_EQ(epc_contact_set_state(scratch_.get(), state.data(), state_size_), EPC_OK) << epc_last_error();
    EXPECT_EQ(epc_contact_update(scratch_.get(), overlap, &s.force, &s.stiffness, &s.radius), EPC_OK)
        << epc_last_error();
    s.branch = branch_of(scratch_.get());
    return s;
}

// The branch changed between `from` and `to`: find the switch between adjacent doubles, evaluating from the
// state the contact had before the step, and compare the forces on both sides.
void PathWalker::check_switch(const std::vector<double>& before, double from, double to) {
    ++stats_.switches;
    double lo = from, hi = to;
    Sample a = evaluate_from(before, lo), b = evaluate_from(before, hi);
    // The step's start evaluated again from the same state must reproduce the recorded force (an update is a
    // function of state and overlap; a second update at the same overlap changes nothing).
    const double scale = std::max({force_scale_, a.force, force_, 1e-300});
    EXPECT_LE(std::fabs(a.force - force_), switch_tolerance * std::max(force_, 1e-6 * scale))
        << "re-evaluating the previous overlap gives another force at " << where(to);
    for (int i = 0; i < 4000 && a.branch != b.branch; ++i) {
        const double mid = lo + 0.5 * (hi - lo);
        if (mid == lo || mid == hi) break;
        const Sample m = evaluate_from(before, mid);
        if (m.branch == a.branch) {
            lo = mid;
            a = m;
        } else {
            hi = mid;
            b = m;
        }
    }
    const double jump = std::fabs(a.force - b.force) / std::max({a.force, b.force, 1e-6 * scale});
    stats_.max_jump = std::max(stats_.max_jump, jump);
    EXPECT_LE(jump, switch_tolerance) << "force jumps at the switch from branch " << a.branch << " (" << a.force
                                      << " N at " << lo << " m) to branch " << b.branch << " (" << b.force
                                      << " N at " << hi << " m), " << where(to);
}

void PathWalker::step(double overlap) {
    const std::vector<double> before = get_state(contact_.get(), state_size_);
    double f = -1, k = -1, a = -1;
    const int32_t status = epc_contact_update(contact_.get(), overlap, &f, &k, &a);
    ASSERT_EQ(status, EPC_OK) << epc_last_error() << " at " << where(overlap);
    ++stats_.updates;
    const int32_t br = branch_of(contact_.get());
    ASSERT_TRUE(std::isfinite(f) && f >= 0) << "force " << f << " at " << where(overlap);
    ASSERT_TRUE(std::isfinite(k) && k >= 0) << "stiffness " << k << " at " << where(overlap);
    ASSERT_TRUE(std::isfinite(a) && a >= 0) << "contact radius " << a << " at " << where(overlap);
    ASSERT_TRUE(br >= EPC_BRANCH_SEPARATED && br <= EPC_BRANCH_UNLOADING) << "branch " << br << " at " << where(overlap);
    if (overlap <= 0) {
        EXPECT_EQ(f, 0.0) << "a separated contact pushes, " << where(overlap);
    }
    force_scale_ = std::max(force_scale_, f);
    const double reversal = overlap > overlap_ ? force_ - f : overlap < overlap_ ? f - force_ : std::fabs(f - force_);
    const double relative = reversal / std::max({f, force_, 1e-6 * force_scale_, 1e-300});
    if (reversal > 0) stats_.max_monotone_violation = std::max(stats_.max_monotone_violation, relative);
    EXPECT_LE(relative, monotone_tolerance) << "force not monotone in the overlap: " << f << " N at " << where(overlap);
    // A state an update produced is a state "an update could produce": set_state must take it back.
    const std::vector<double> after = get_state(contact_.get(), state_size_);
    if (epc_contact_set_state(scratch_.get(), after.data(), state_size_) != EPC_OK && stats_.rejected_states++ == 0)
        ADD_FAILURE() << "the state this update produced is rejected by epc_contact_set_state (first of this walk "
                         "shown): "
                      << epc_last_error() << ", " << where(overlap);
    if (br != branch_) check_switch(before, overlap_, overlap);
    const double dw = 0.5 * (f + force_) * (overlap - overlap_);
    work_ += dw;
    if (dw > 0) loading_work_ += dw;
    overlap_ = overlap;
    force_ = f;
    branch_ = br;
}

void PathWalker::walk_to(double target, int substeps) {
    const double from = overlap_;
    for (int i = 1; i <= substeps && !::testing::Test::HasFatalFailure(); ++i)
        step(i == substeps ? target : from + (target - from) * i / substeps);
}

double PathWalker::recoverable_work(int substeps) {
    const std::vector<double> state = get_state(contact_.get(), state_size_);
    EXPECT_EQ(epc_contact_set_state(scratch_.get(), state.data(), state_size_), EPC_OK);
    double previous_overlap = overlap_, previous_force = force_, returned = 0.0;
    for (int i = 1; i <= substeps; ++i) {
        const double d = i == substeps ? 0.0 : overlap_ * (1.0 - static_cast<double>(i) / substeps);
        double f = -1;
        EXPECT_EQ(epc_contact_update(scratch_.get(), d, &f, nullptr, nullptr), EPC_OK) << epc_last_error();
        returned += 0.5 * (f + previous_force) * (previous_overlap - d);
        previous_overlap = d;
        previous_force = f;
    }
    return returned;
}

void PathWalker::check_closed_cycle_to_separation(int substeps) {
    if (overlap_ <= 0) return;
    expect_no_energy_created(work_ - recoverable_work(substeps), loading_work_,
                             "from a fresh contact along the path so far, then unloaded to separation");
}

void PathWalker::check_cycle_since(const Mark& start, const std::string& what) {
    EXPECT_EQ(overlap_, start.overlap) << "not a closed cycle: " << what;
    expect_no_energy_created(work_ - start.work, loading_work_ - start.loading_work, what);
}

void PathWalker::expect_no_energy_created(double cycle, double taken, const std::string& what) {
    const double relative = taken > 0 ? cycle / taken : cycle;
    stats_.min_cycle_work = std::min(stats_.min_cycle_work, relative);
    EXPECT_GE(cycle, -energy_tolerance * taken)
        << "energy created over a closed cycle (" << what << "): work " << cycle << " J against loading work "
        << taken << " J, " << where(overlap_);
}

}  // namespace stress
