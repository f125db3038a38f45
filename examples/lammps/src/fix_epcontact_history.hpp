// Checks of the contact history of pair_style epcontact, which lives in LAMMPS's own per-neighbour mechanism
// (fix NEIGH_HISTORY, see pair_epcontact.hpp); this fix stores no history itself. The pair style creates it at its
// first pair_coeff, with ID EPCONTACT_HISTORY, so that thermo can name it.
//
// Output (global vector, computed collectively on request, e.g. thermo f_EPCONTACT_HISTORY[1..6]):
//   1 records: a contact seen from each of its two atoms (the owner of the list entry and the partner), so 2 per
//     contact. With newton off a contact between atoms of two ranks (or across a periodic boundary) is evaluated
//     twice, once on each side, and each side's entry is its own record; otherwise the partner's record is the
//     owner's with the swap rule (each state slot times epc_law_state_slot_swap_sign), as LAMMPS hands it over.
//   2 contacts (record pairs found), 3 unpaired records (a contact seen from one atom only), 4 mismatched pairs
//     (the two records disagree with the swap rule beyond mismatch_tolerance), 5 largest relative deviation
//     between the two records of any contact, 6 contacts that atoms carried to this rank when they migrated
//     (their list entries in contact at departure; cumulative, summed over ranks).
// It also refreshes the per-atom history of fix NEIGH_HISTORY before a restart file is written during a run.
#pragma once

#include <vector>

#include "fix.h"

namespace epc_lammps {

class FixEpcontactHistory : public LAMMPS_NS::Fix {
public:
    static constexpr const char* style_name = "EPCONTACT/HISTORY";
    static constexpr const char* fix_id = "EPCONTACT_HISTORY";
    // The two evaluations of a contact across ranks or a periodic boundary have inputs that differ by round-off
    // (x_j + L − x_i and x_i − L − x_j round differently); incremental state accumulates that as a random walk,
    // measured up to ~4e-9 relative over 10^4 steps. A real fault — a missed or doubled update, a stale copy
    // after migration, a wrong swap sign — shows as at least the relative size of one step's increment (~1e-3
    // for the tangential spring and the maximum overlap) or as O(1).
    static constexpr double mismatch_tolerance = 1e-6;

    // args: ID group EPCONTACT/HISTORY
    FixEpcontactHistory(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    ~FixEpcontactHistory() override;
    int setmask() override;
    void pre_exchange() override;
    // Brings the pair style's fix NEIGH_HISTORY up to date before a restart file is written during a run (see
    // PairEpcontact::ensure_history); writes an empty global record.
    void write_restart(FILE* fp) override;
    void restart(char*) override {}
    double compute_vector(int n) override;

    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override { contacts_[i] = 0.0; }
    int pack_exchange(int i, double* buf) override;
    int unpack_exchange(int nlocal, double* buf) override;
    double memory_usage() override { return contacts_.capacity() * sizeof(double); }

private:
    void check_consistency();

    std::vector<double> contacts_;  // per atom: its list entries in contact, counted before each exchange
    long long checked_step_ = -1;
    double check_[5] = {0, 0, 0, 0, 0};
    double migrated_ = 0.0;
};

}  // namespace epc_lammps
