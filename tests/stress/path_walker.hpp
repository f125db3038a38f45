// Drives one contact handle along an overlap path in fine substeps and checks, on every update, the invariants
// every normal law owes its host:
//   - the status is EPC_OK, the force is finite and >= 0, the stiffness and contact radius finite and >= 0;
//   - loading is monotone (F does not drop while δ grows) and so is unloading (F does not rise while δ falls);
//   - continuity at every branch switch: the switch is located between adjacent doubles by bisection (from the
//     state before the step, on a scratch contact), and the force on both sides may differ by at most
//     1e-9 relative (floor: 1e-6 of the path's force scale, so "0 versus 1e-30 N" at separation is not a jump);
//   - energy: the work ∫F dδ is integrated with the trapezoid rule over the substeps; closed overlap cycles
//     may not return more work than they took, within a tolerance relative to the loading work.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "law_catalogue.hpp"

namespace stress {

struct WalkStats {
    int64_t updates = 0;
    int64_t switches = 0;       // branch switches located by bisection
    double max_jump = 0.0;      // largest relative force jump found at a switch
    double max_monotone_violation = 0.0;
    double min_cycle_work = 0.0; // most negative closed-cycle work / loading work seen (≤ 0 is creation)
    int64_t rejected_states = 0; // states produced by an update that epc_contact_set_state refuses
};

class PathWalker {
public:
    PathWalker(const epc_law* law, double effective_radius, std::string label);

    // Walks from the current overlap to target in `substeps` equal steps, checking every step.
    void walk_to(double target, int substeps);
    // One update at `overlap`, checked against the previous one.
    void step(double overlap);
    // Work the contact would return if unloaded from here to separation in `substeps` steps (on a scratch
    // contact: this contact is not touched). The closed cycle "everything so far, then unload to 0" must have
    // taken at least that much: checked by check_closed_cycle_to_separation().
    double recoverable_work(int substeps);
    void check_closed_cycle_to_separation(int substeps);

    // A point of the path to close a cycle on: walk away, come back to mark.overlap, then check_cycle_since().
    struct Mark {
        double overlap, work, loading_work;
    };
    Mark mark() const { return Mark{overlap_, work_, loading_work_}; }
    // The work of the cycle from the mark to now (same overlap) may not be negative beyond the tolerance.
    void check_cycle_since(const Mark& start, const std::string& what);
    double work() const { return work_; }
    double loading_work() const { return loading_work_; }

    double overlap() const { return overlap_; }
    double force() const { return force_; }
    int32_t branch() const { return branch_; }
    const WalkStats& stats() const { return stats_; }
    epc_contact* contact() const { return contact_.get(); }
    // Relative tolerance on energy balances (trapezoid error of the substeps, see walk_to callers).
    double energy_tolerance = 1e-6;

private:
    struct Sample {
        double force, stiffness, radius;
        int32_t branch;
    };
    Sample evaluate_from(const std::vector<double>& state, double overlap);
    void check_switch(const std::vector<double>& state_before, double from, double to);
    std::string where(double overlap) const;
    void expect_no_energy_created(double cycle_work, double loading_work, const std::string& what);

    const epc_law* law_;
    double radius_;
    std::string label_;
    int64_t state_size_ = 0;
    ContactPtr contact_, scratch_;
    double overlap_ = 0.0, force_ = 0.0, work_ = 0.0, loading_work_ = 0.0, force_scale_ = 0.0;
    int32_t branch_ = EPC_BRANCH_SEPARATED;
    WalkStats stats_;
};

}  // namespace stress
