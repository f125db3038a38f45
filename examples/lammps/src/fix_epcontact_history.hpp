// Per-contact history of the epcontact pair style, kept per atom so that it follows atoms through reneighbouring,
// sorting, migration to other ranks and restart files (LAMMPS calls the grow/copy/exchange/restart callbacks).
//
// Layout: atom i holds a list of records, one per touching partner, each `width()` doubles:
//   [partner tag, stamp, law index, state slot 0 .. state slot dnum-1]
// stored contiguously for all atoms: atom i's records start at i * capacity * width() in one array (capacity: the
// most partners any atom has had, doubled when exceeded). LAMMPS sorts atoms spatially, so the records of
// neighbouring atoms are neighbours in memory: a vector per atom was measured ~2x slower for Thornton.
// With `newton off` BOTH atoms of a contact hold a record: atom i's state is the contact seen with i as body 1,
// atom j's is the same contact with j as body 1, i.e. i's state with each slot multiplied by
// epc_law_state_slot_swap_sign. A contact between atoms on two ranks is thus evaluated on both ranks, each updating
// the record of its own atom; a contact within one rank updates both records at once.
//
// Contacts of a law without state (bare Hertz, Hertz with damping only) keep no record at all.
//
// The stamp marks the force evaluation that last touched a record; records not touched by an evaluation (the
// spheres separated) are dropped at its end, so between steps every record is a live contact.
//
// Output (global vector, computed collectively on request, e.g. thermo f_EPC_HISTORY[1..5]):
//   1 records, 2 contacts (record pairs found), 3 unpaired records (history on one atom only),
//   4 mismatched pairs (the two copies disagree with the swap rule beyond mismatch_tolerance), 5 largest relative
//   deviation between the two copies of any contact, 6 records that arrived with atoms migrating from another
//   rank (cumulative, this process).
#pragma once

#include <algorithm>
#include <vector>

#include "fix.h"

namespace epc_lammps {

class FixEpcontactHistory : public LAMMPS_NS::Fix {
public:
    static constexpr const char* style_name = "EPCONTACT/HISTORY";
    static constexpr const char* fix_id = "EPCONTACT_HISTORY";
    // Two copies of one contact are updated by two evaluations whose inputs differ by round-off only where the
    // contact crosses a periodic boundary (x_j + L − x_i and x_i − L − x_j round differently); incremental
    // state accumulates that as a random walk, measured up to ~4e-9 relative over 10^4 steps. A real fault — a
    // missed or doubled update, a stale copy after migration, a wrong swap sign — shows as at least the relative
    // size of one step's increment (~1e-3 for the tangential spring and the maximum overlap) or as O(1).
    static constexpr double mismatch_tolerance = 1e-6;

    // args: ID group EPCONTACT/HISTORY dnum
    FixEpcontactHistory(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg);
    ~FixEpcontactHistory() override;
    int setmask() override { return 0; }

    int dnum() const { return dnum_; }
    // The pair style creates this fix at its first pair_coeff (so thermo can name it) and sets, at init when all
    // laws are known, the slot count and the law layout: per law index (law id, effects, state size). Records
    // made under another layout (a restart file of a run with other pair coefficients, or pair_coeff changed
    // between runs) cannot be read under this one: they are dropped, with a warning, and those contacts start
    // afresh. Returns the number of records dropped (all ranks).
    long long set_layout(int dnum, const std::vector<double>& layout);
    int width() const { return dnum_ + header; }
    static constexpr int header = 3;  // partner tag, stamp, law index

    // One pass per force evaluation: begin_pass() returns the stamp; find_or_add returns the index of atom i's
    // record for the partner, stamping it; end_pass() drops every unstamped record of local atoms.
    double begin_pass();
    // Inline: called twice per contact per step from the pair style's loop.
    int find(int i, double partner_tag) const {
        const int w = width();
        const double* r = record(i, 0);
        const int n = count_[i];
        for (int k = 0; k < n; ++k, r += w)
            if (*r == partner_tag) return k;
        return -1;
    }
    int find_or_add(int i, double partner_tag, int law, bool& added) {
        int k = find(i, partner_tag);
        if (k >= 0) {
            double* r = record(i, k);
            added = r[2] != law;
            if (added) reset_record(r);  // the pair's law changed (an atom changed type): start afresh
        } else {
            k = add_record(i, partner_tag);
            added = true;
        }
        double* r = record(i, k);
        r[1] = stamp_;
        r[2] = law;
        return k;
    }
    double* state(int i, int r) { return record(i, r) + header; }
    void end_pass(int nlocal);
    // Swap signs of the slots of each law (for the consistency check), set by the pair style.
    void set_swap_signs(const std::vector<std::vector<int>>& signs) { swap_signs_ = signs; }

    void write_restart(FILE* fp) override;
    void restart(char* buf) override;
    void grow_arrays(int nmax) override;
    void copy_arrays(int i, int j, int delflag) override;
    void set_arrays(int i) override;
    int pack_exchange(int i, double* buf) override;
    int unpack_exchange(int nlocal, double* buf) override;
    int pack_restart(int i, double* buf) override;
    void unpack_restart(int nlocal, int nth) override;
    int size_restart(int nlocal) override;
    int maxsize_restart() override;
    double compute_vector(int n) override;
    double memory_usage() override;

private:
    void update_maxexchange();
    void check_consistency();
    void reset_record(double* r) { std::fill(r + header, r + width(), 0.0); }
    int add_record(int i, double partner_tag);
    double* record(int i, int r) { return data_.data() + (static_cast<std::size_t>(i) * capacity_ + r) * width(); }
    const double* record(int i, int r) const {
        return data_.data() + (static_cast<std::size_t>(i) * capacity_ + r) * width();
    }
    // Re-lays the array for `capacity` records per atom and `dnum` slots, keeping the records (dnum only changes
    // while there are none).
    void relayout(int capacity, int dnum);
    void ensure_capacity(int records) {
        if (records > capacity_) relayout(std::max(records, 2 * capacity_), dnum_);
    }

    int dnum_ = 0;
    double stamp_ = 0.0;
    int nmax_ = 0;
    int capacity_ = 8;            // records per atom
    std::vector<int> count_;      // records of each atom
    std::vector<double> data_;    // nmax_ * capacity_ * width()
    std::vector<std::vector<int>> swap_signs_;
    std::vector<double> layout_;  // as set by the pair style, or as read from a restart file
    long long checked_step_ = -1;
    double check_[5] = {0, 0, 0, 0, 0};
    double migrated_records_ = 0.0;
};

}  // namespace epc_lammps
