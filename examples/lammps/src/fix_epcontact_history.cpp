#include "fix_epcontact_history.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "pair_epcontact.hpp"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace epc_lammps {

namespace {
PairEpcontact* epcontact_pair(Force* force) {
    return static_cast<PairEpcontact*>(force->pair_match("epcontact", 1));
}
}  // namespace

FixEpcontactHistory::FixEpcontactHistory(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
    if (narg != 3) error->all(FLERR, std::string("fix EPCONTACT/HISTORY: expected ID group EPCONTACT/HISTORY"));
    restart_global = 1;
    vector_flag = 1;
    size_vector = 6;
    global_freq = 1;
    extvector = 0;
    maxexchange = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
}

FixEpcontactHistory::~FixEpcontactHistory() { atom->delete_callback(id, Atom::GROW); }

int FixEpcontactHistory::setmask() { return PRE_EXCHANGE; }

void FixEpcontactHistory::pre_exchange() {
    // Before atoms migrate, while the list still indexes them: each atom's entries in contact.
    std::fill(contacts_.begin(), contacts_.begin() + atom->nlocal, 0.0);
    const PairEpcontact* pair = epcontact_pair(force);
    if (!pair || !pair->history() || !pair->neighbour_list()) return;
    const NeighList* list = pair->neighbour_list();
    int** touch = pair->history().firstflag();
    if (!touch || pair->history().nlocal_neigh() != atom->nlocal) return;
    for (int ii = 0; ii < list->inum; ++ii) {
        const int i = list->ilist[ii];
        for (int jj = 0; jj < list->numneigh[i]; ++jj) contacts_[i] += touch[i][jj] ? 1.0 : 0.0;
    }
}

void FixEpcontactHistory::write_restart(FILE* fp) {
    // During a run (restart every N steps) the list is that of the step just computed: hand its history to the
    // atoms. Outside a run the last run's post_run did, and the list may no longer match the atoms.
    PairEpcontact* pair = epcontact_pair(force);
    if (update->whichflag != 0 && pair && pair->history()) pair->history().fix()->pre_exchange();
    if (comm->me == 0) {
        const int size = 0;
        fwrite(&size, sizeof(int), 1, fp);
    }
}

void FixEpcontactHistory::grow_arrays(int nmax) {
    if (contacts_.size() < static_cast<std::size_t>(nmax)) contacts_.resize(nmax, 0.0);
}

void FixEpcontactHistory::copy_arrays(int i, int j, int) { contacts_[j] = contacts_[i]; }

int FixEpcontactHistory::pack_exchange(int i, double* buf) {
    buf[0] = contacts_[i];
    return 1;
}

int FixEpcontactHistory::unpack_exchange(int nlocal, double* buf) {
    contacts_[nlocal] = buf[0];
    migrated_ += buf[0];
    return 1;
}

double FixEpcontactHistory::compute_vector(int n) {
    if (n == 5) {
        double all = 0.0;
        MPI_Allreduce(&migrated_, &all, 1, MPI_DOUBLE, MPI_SUM, world);
        return all;
    }
    if (checked_step_ != static_cast<long long>(update->ntimestep)) {
        check_consistency();
        checked_step_ = update->ntimestep;
    }
    return check_[n];
}

// Gathers every record (owner tag, partner tag, law index, state) on rank 0 and pairs the two records of each
// contact.
void FixEpcontactHistory::check_consistency() {
    const PairEpcontact* pair = epcontact_pair(force);
    int width = 0;  // state slots per record
    std::vector<std::vector<int>> signs;
    if (pair) {
        for (const ContactBatch& b : pair->batches()) {
            width = std::max<int>(width, static_cast<int>(b.state_size));
            signs.push_back(b.swap_signs);
        }
    }
    const int rw = 3 + width;
    std::vector<double> mine;
    if (pair && pair->history() && pair->neighbour_list() && pair->history().nlocal_neigh() == atom->nlocal) {
        const NeighList* list = pair->neighbour_list();
        int** touch = pair->history().firstflag();
        double** value = pair->history().firstvalue();
        const int dnum = pair->size_history();
        const int nlocal = atom->nlocal;
        const bool newton = force->newton_pair != 0;
        for (int ii = 0; ii < list->inum; ++ii) {
            const int i = list->ilist[ii];
            for (int jj = 0; jj < list->numneigh[i]; ++jj) {
                if (!touch[i][jj]) continue;
                const int j = list->firstneigh[i][jj] & NEIGHMASK;
                const double* h = &value[i][jj * dnum];
                const int law = static_cast<int>(h[0]) - 1;
                const double* s = h + PairEpcontact::history_header;
                mine.push_back(static_cast<double>(atom->tag[i]));
                mine.push_back(static_cast<double>(atom->tag[j]));
                mine.push_back(law);
                mine.insert(mine.end(), s, s + width);
                // The partner's record, where no second evaluation makes one: LAMMPS's hand-over.
                if ((j < nlocal || newton) && law >= 0 && law < static_cast<int>(signs.size())) {
                    mine.push_back(static_cast<double>(atom->tag[j]));
                    mine.push_back(static_cast<double>(atom->tag[i]));
                    mine.push_back(law);
                    for (int k = 0; k < width; ++k)
                        mine.push_back(k < static_cast<int>(signs[law].size()) ? signs[law][k] * s[k] : 0.0);
                }
            }
        }
    }
    int count = static_cast<int>(mine.size());
    std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
    std::vector<double> all;
    if (comm->me == 0) {
        for (int p = 1; p < comm->nprocs; ++p) displs[p] = displs[p - 1] + counts[p - 1];
        all.resize(displs.back() + counts.back());
    }
    MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, world);
    double result[5] = {0, 0, 0, 0, 0};
    if (comm->me == 0) {
        std::map<std::pair<double, double>, std::size_t> by_pair;
        for (std::size_t k = 0; k < all.size(); k += rw) by_pair[{all[k], all[k + 1]}] = k;
        result[0] = static_cast<double>(by_pair.size());
        for (const auto& [key, k] : by_pair) {
            if (key.first > key.second) continue;  // each contact once, from its lower tag
            auto other = by_pair.find({key.second, key.first});
            if (other == by_pair.end()) {
                result[2] += 1;
                continue;
            }
            result[1] += 1;
            const std::size_t o = other->second;
            const int law = static_cast<int>(all[k + 2]);
            if (law != static_cast<int>(all[o + 2]) || law < 0 || law >= static_cast<int>(signs.size())) {
                result[3] += 1;
                continue;
            }
            // Relative deviation: scalar slots (swap sign +1) each against its own size, vector slots (−1: force
            // and torque components) against the largest component of the contact, so that a component that is
            // round-off next to the others does not count as a disagreement.
            const std::vector<int>& sg = signs[law];
            double vector_scale = 0.0;
            for (int s = 0; s < static_cast<int>(sg.size()); ++s)
                if (sg[s] < 0) vector_scale = std::max({vector_scale, std::fabs(all[k + 3 + s]), std::fabs(all[o + 3 + s])});
            double deviation = 0.0;
            for (int s = 0; s < static_cast<int>(sg.size()); ++s) {
                const double a = all[k + 3 + s], b = sg[s] * all[o + 3 + s];
                const double scale = sg[s] < 0 ? vector_scale : std::max(std::fabs(a), std::fabs(b));
                if (scale > 0.0) deviation = std::max(deviation, std::fabs(a - b) / scale);
            }
            if (deviation > mismatch_tolerance) result[3] += 1;
            result[4] = std::max(result[4], deviation);
        }
        // Records whose partner holds none, counted from the partner's side too.
        for (const auto& [key, k] : by_pair)
            if (key.first > key.second && by_pair.find({key.second, key.first}) == by_pair.end()) result[2] += 1;
    }
    MPI_Bcast(result, 5, MPI_DOUBLE, 0, world);
    std::copy(result, result + 5, check_);
}

}  // namespace epc_lammps
