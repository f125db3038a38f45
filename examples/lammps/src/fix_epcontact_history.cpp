#include "fix_epcontact_history.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace epc_lammps {

FixEpcontactHistory::FixEpcontactHistory(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
    if (narg != 4) error->all(FLERR, std::string("fix EPCONTACT/HISTORY: expected ID group EPCONTACT/HISTORY dnum"));
    dnum_ = std::atoi(arg[3]);
    if (dnum_ < 0 || dnum_ > 64) error->all(FLERR, std::string("fix EPCONTACT/HISTORY: bad dnum ") + arg[3]);
    restart_peratom = 1;
    restart_global = 1;
    create_attribute = 1;
    maxexchange_dynamic = 1;
    maxexchange = 1;
    vector_flag = 1;
    size_vector = 6;
    global_freq = 1;
    extvector = 0;
    grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
}

FixEpcontactHistory::~FixEpcontactHistory() {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
}

long long FixEpcontactHistory::set_layout(int dnum, const std::vector<double>& layout) {
    // Collective: a rank without atoms has not seen the slot count of a restart file (unpack_restart is per
    // atom), so every rank takes the same decision from the reduced view.
    int file_dnum = dnum_, file_dnum_all = 0;
    MPI_Allreduce(&file_dnum, &file_dnum_all, 1, MPI_INT, MPI_MAX, world);
    int differs = file_dnum_all != dnum || layout != layout_, differs_all = 0;
    MPI_Allreduce(&differs, &differs_all, 1, MPI_INT, MPI_MAX, world);
    long long dropped = 0, dropped_all = 0;
    if (differs_all) {
        for (int i = 0; i < atom->nlocal; ++i) dropped += count_[i];
        std::fill(count_.begin(), count_.end(), 0);
        MPI_Allreduce(&dropped, &dropped_all, 1, MPI_LONG_LONG, MPI_SUM, world);
        if (dropped_all > 0 && comm->me == 0)
            error->warning(FLERR, "epcontact: " + std::to_string(dropped_all) +
                                      " contact history records were made under other pair coefficients; dropped");
    }
    if (dnum != dnum_) relayout(capacity_, dnum);
    layout_ = layout;
    return dropped_all;
}

void FixEpcontactHistory::relayout(int capacity, int dnum) {
    const int old_width = width(), new_width = dnum + header;
    std::vector<double> fresh(static_cast<std::size_t>(nmax_) * capacity * new_width, 0.0);
    for (int i = 0; i < nmax_; ++i) {
        if (dnum != dnum_) count_[i] = 0;
        for (int r = 0; r < count_[i]; ++r)
            std::copy(record(i, r), record(i, r) + old_width,
                      fresh.data() + (static_cast<std::size_t>(i) * capacity + r) * new_width);
    }
    data_.swap(fresh);
    capacity_ = capacity;
    dnum_ = dnum;
}

// Global restart: the law layout the records were made under.
void FixEpcontactHistory::write_restart(FILE* fp) {
    if (comm->me != 0) return;
    std::vector<double> list;
    list.push_back(static_cast<double>(layout_.size()));
    list.insert(list.end(), layout_.begin(), layout_.end());
    const int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
}

void FixEpcontactHistory::restart(char* buf) {
    const double* list = reinterpret_cast<const double*>(buf);
    const std::size_t n = static_cast<std::size_t>(list[0]);
    layout_.assign(list + 1, list + 1 + n);
}

double FixEpcontactHistory::begin_pass() { return stamp_ += 1.0; }

int FixEpcontactHistory::add_record(int i, double partner_tag) {
    ensure_capacity(count_[i] + 1);
    const int k = count_[i]++;
    double* r = record(i, k);
    std::fill(r, r + width(), 0.0);  // an all-zero state is a fresh contact for every law
    r[0] = partner_tag;
    return k;
}

void FixEpcontactHistory::end_pass(int nlocal) {
    const int w = width();
    for (int i = 0; i < nlocal; ++i) {
        int kept = 0;
        for (int k = 0; k < count_[i]; ++k)
            if (record(i, k)[1] == stamp_) {
                if (kept != k) std::copy(record(i, k), record(i, k) + w, record(i, kept));
                ++kept;
            }
        count_[i] = kept;
    }
    update_maxexchange();
    checked_step_ = -1;  // the records changed: check again when asked
}

void FixEpcontactHistory::update_maxexchange() {
    int longest = 0;
    for (int i = 0; i < atom->nlocal; ++i) longest = std::max(longest, count_[i]);
    // Comm re-reads maxexchange before each exchange (maxexchange_dynamic); leave room for one more contact.
    maxexchange = (longest + 1) * width() + 1;
}

void FixEpcontactHistory::grow_arrays(int nmax) {
    if (nmax <= nmax_) return;
    nmax_ = nmax;
    count_.resize(nmax, 0);
    data_.resize(static_cast<std::size_t>(nmax) * capacity_ * width(), 0.0);
}

void FixEpcontactHistory::copy_arrays(int i, int j, int) {
    count_[j] = count_[i];
    std::copy(record(i, 0), record(i, 0) + count_[i] * width(), record(j, 0));
}

void FixEpcontactHistory::set_arrays(int i) { count_[i] = 0; }

int FixEpcontactHistory::pack_exchange(int i, double* buf) {
    const int n = count_[i] * width();
    buf[0] = n;
    std::copy(record(i, 0), record(i, 0) + n, buf + 1);
    return 1 + n;
}

int FixEpcontactHistory::unpack_exchange(int nlocal, double* buf) {
    const int n = static_cast<int>(buf[0]);
    const int records = n / width();
    ensure_capacity(records);
    count_[nlocal] = records;
    std::copy(buf + 1, buf + 1 + n, record(nlocal, 0));
    migrated_records_ += records;
    maxexchange = std::max(maxexchange, n + width() + 1);  // the atom may travel on in this exchange
    return 1 + n;
}

// Restart: [count of values including this one, width, record doubles...]
int FixEpcontactHistory::pack_restart(int i, double* buf) {
    const int n = count_[i] * width();
    buf[1] = width();
    std::copy(record(i, 0), record(i, 0) + n, buf + 2);
    buf[0] = 2 + n;
    return 2 + n;
}

void FixEpcontactHistory::unpack_restart(int nlocal, int nth) {
    double** extra = atom->extra;
    int m = 0;
    for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
    const int count = static_cast<int>(extra[nlocal][m]);
    const int stored_width = static_cast<int>(extra[nlocal][m + 1]);
    // The fix is created (by pair_coeff) before the laws are known: it takes the width of the file, and the
    // pair style's init drops the records if the laws now differ (set_layout).
    if (stored_width != width()) {
        bool empty = true;
        for (int k = 0; k < nlocal && empty; ++k) empty = count_[k] == 0;
        if (!empty || stored_width < header)
            error->one(FLERR, "epcontact history in the restart file has " + std::to_string(stored_width - header) +
                                  " state slots per contact, this run has " + std::to_string(dnum_));
        relayout(capacity_, stored_width - header);
    }
    const int records = (count - 2) / width();
    ensure_capacity(records);
    count_[nlocal] = records;
    std::copy(extra[nlocal] + m + 2, extra[nlocal] + m + count, record(nlocal, 0));
    // Stamps of another run mean nothing here; -1 is never a pass stamp.
    for (int k = 0; k < records; ++k) record(nlocal, k)[1] = -1.0;
    // The setup of the next run exchanges atoms before any force evaluation: size the buffers for these records.
    maxexchange = std::max(maxexchange, (records + 1) * width() + 1);
}

int FixEpcontactHistory::size_restart(int nlocal) { return 2 + count_[nlocal] * width(); }

int FixEpcontactHistory::maxsize_restart() {
    int longest = 0;
    for (int i = 0; i < atom->nlocal; ++i) longest = std::max(longest, count_[i]);
    int all = 0;
    MPI_Allreduce(&longest, &all, 1, MPI_INT, MPI_MAX, world);
    return all * width() + 2;
}

double FixEpcontactHistory::memory_usage() {
    return data_.capacity() * sizeof(double) + count_.capacity() * sizeof(int);
}

double FixEpcontactHistory::compute_vector(int n) {
    if (n == 5) {
        double mine = migrated_records_, all = 0.0;
        MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
        return all;
    }
    if (checked_step_ != static_cast<long long>(update->ntimestep)) {
        check_consistency();
        checked_step_ = update->ntimestep;
    }
    return check_[n];
}

// Gathers every record (owner tag, partner tag, state) on rank 0 and pairs the two copies of each contact.
void FixEpcontactHistory::check_consistency() {
    const int w = width();
    std::vector<double> mine;
    for (int i = 0; i < atom->nlocal; ++i)
        for (int k = 0; k < count_[i]; ++k) {
            const double* r = record(i, k);
            mine.push_back(static_cast<double>(atom->tag[i]));
            mine.push_back(r[0]);
            mine.insert(mine.end(), r + 2, r + w);  // law index, state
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
        const int rw = dnum_ + 3;  // owner, partner, law index, state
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
            if (law != static_cast<int>(all[o + 2]) || law < 0 || law >= static_cast<int>(swap_signs_.size())) {
                result[3] += 1;
                continue;
            }
            // Relative deviation: scalar slots (swap sign +1) each against its own size, vector slots (−1: force
            // and torque components) against the largest component of the contact, so that a component that is
            // round-off next to the others does not count as a disagreement.
            const std::vector<int>& signs = swap_signs_[law];
            double vector_scale = 0.0;
            for (int s = 0; s < static_cast<int>(signs.size()); ++s)
                if (signs[s] < 0) vector_scale = std::max({vector_scale, std::fabs(all[k + 3 + s]), std::fabs(all[o + 3 + s])});
            double deviation = 0.0;
            for (int s = 0; s < static_cast<int>(signs.size()); ++s) {
                const double a = all[k + 3 + s], b = signs[s] * all[o + 3 + s];
                const double scale = signs[s] < 0 ? vector_scale : std::max(std::fabs(a), std::fabs(b));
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
