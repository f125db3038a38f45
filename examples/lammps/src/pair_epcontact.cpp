#include "pair_epcontact.hpp"

#include <cmath>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_epcontact_history.hpp"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "type_range.hpp"
#include "update.h"

using namespace LAMMPS_NS;

namespace epc_lammps {

namespace {
inline void cross(const double* a, const double* b, double* c) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}
}  // namespace

PairEpcontact::PairEpcontact(LAMMPS* lmp) : Pair(lmp) {
    single_enable = 0;
    restartinfo = 0;  // pair_style/pair_coeff are given again after read_restart; the history fix is restored
    no_virial_fdotr_compute = 1;
    finitecutflag = 1;
}

PairEpcontact::~PairEpcontact() {
    if (allocated) {
        memory->destroy(setflag);
        memory->destroy(cutsq);
    }
    for (epc_law*& l : owned_laws_) epc_law_destroy(&l);
    epc_scene_destroy(&scene_);
    if (history_ && modify->nfix && modify->find_fix(FixEpcontactHistory::fix_id) >= 0)
        modify->delete_fix(FixEpcontactHistory::fix_id);
}

void PairEpcontact::allocate() {
    allocated = 1;
    const int n = atom->ntypes;
    memory->create(setflag, n + 1, n + 1, "pair:setflag");
    memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) setflag[i][j] = 0;
    specs_.assign(n + 1, std::vector<LawSpec>(n + 1));
    spec_set_.assign(n + 1, std::vector<int>(n + 1, 0));
    law_index_.assign(n + 1, std::vector<int>(n + 1, -1));
}

void PairEpcontact::settings(int narg, char** arg) {
    if (narg > 1) error->all(FLERR, std::string("pair_style epcontact: expected at most one argument (R_max)"));
    radius_max_setting_ = 0.0;
    if (narg == 1) {
        char* end = nullptr;
        radius_max_setting_ = std::strtod(arg[0], &end);
        if (!end || *end || !(radius_max_setting_ > 0.0) || !std::isfinite(radius_max_setting_))
            error->all(FLERR, std::string("pair_style epcontact: R_max must be a finite number > 0, got ") + arg[0]);
    }
}

void PairEpcontact::coeff(int narg, char** arg) {
    if (narg < 3) error->all(FLERR, std::string("pair_coeff epcontact: expected I J LAW ... or * * scene FILE NAMES"));
    if (!allocated) allocate();
    ensure_history();
    const int ntypes = atom->ntypes;
    std::vector<std::string> words(arg, arg + narg);
    if (words[2] == "scene") {
        if (words[0] != "*" || words[1] != "*")
            error->all(FLERR, std::string("pair_coeff epcontact scene: use pair_coeff * * scene FILE NAME_1 .. NAME_n"));
        if (narg != 4 + ntypes)
            error->all(FLERR, "pair_coeff epcontact scene: expected " + std::to_string(ntypes) +
                                  " material names (one per atom type, NULL for none), got " +
                                  std::to_string(narg - 4));
        epc_scene* scene = nullptr;
        if (epc_scene_load_file(arg[3], &scene) != EPC_OK)
            error->all(FLERR, std::string("pair_coeff epcontact scene ") + arg[3] + ": " + epc_last_error());
        epc_scene_destroy(&scene_);
        scene_ = scene;
        scene_mode_ = true;
        for (epc_law*& l : owned_laws_) epc_law_destroy(&l);
        owned_laws_.clear();
        laws_.clear();
        batches_.clear();
        for (int i = 1; i <= ntypes; ++i)
            for (int j = i; j <= ntypes; ++j) {
                const std::string &a = words[3 + i], &b = words[3 + j];
                int index = -1;
                if (a != "NULL" && b != "NULL") {
                    const epc_law* law = nullptr;
                    if (epc_scene_law(scene_, a.c_str(), b.c_str(), &law) != EPC_OK)
                        error->all(FLERR, "pair_coeff epcontact scene: types " + std::to_string(i) + " (" + a +
                                              ") and " + std::to_string(j) + " (" + b + "): " + epc_last_error());
                    if (law) index = add_law(law, false);
                }
                law_index_[i][j] = law_index_[j][i] = index;
                setflag[i][j] = 1;
            }
        laws_current_ = true;
        return;
    }
    if (scene_mode_)
        error->all(FLERR, std::string("pair_coeff epcontact: cannot mix law coefficients with a scene file"));
    int ilo, ihi, jlo, jhi;
    std::string range_error = parse_type_range(words[0], ntypes, ilo, ihi);
    if (range_error.empty()) range_error = parse_type_range(words[1], ntypes, jlo, jhi);
    if (!range_error.empty()) error->all(FLERR, "pair_coeff epcontact: " + range_error);
    LawSpec spec;
    const std::string err = parse_law_spec(words, 2, EPC_BODY_SPHERE, spec);
    if (!err.empty()) error->all(FLERR, "pair_coeff epcontact: " + err);
    epc_law* probe = nullptr;  // validate now, so the error points at this line
    const std::string law_error = create_law(spec, &probe);
    epc_law_destroy(&probe);
    if (!law_error.empty()) error->all(FLERR, "pair_coeff epcontact " + words[0] + " " + words[1] + ": " + law_error);
    int count = 0;
    for (int i = ilo; i <= ihi; ++i)
        for (int j = std::max(jlo, i); j <= jhi; ++j) {
            specs_[i][j] = spec;
            spec_set_[i][j] = 1;
            setflag[i][j] = 1;
            ++count;
        }
    if (count == 0) error->all(FLERR, std::string("pair_coeff epcontact: no type pair in range"));
    laws_current_ = false;
}

void PairEpcontact::ensure_history() {
    // One fix, with a fixed ID and style, so that read_restart hands it the records of the file and thermo can
    // name it (f_EPCONTACT_HISTORY[k]) as soon as the pair coefficients are given.
    const int ifix = modify->find_fix(FixEpcontactHistory::fix_id);
    if (ifix < 0) {
        modify->add_fix(std::string(FixEpcontactHistory::fix_id) + " all " + FixEpcontactHistory::style_name + " 0", 1);
        history_ = static_cast<FixEpcontactHistory*>(modify->fix[modify->find_fix(FixEpcontactHistory::fix_id)]);
    } else {
        history_ = static_cast<FixEpcontactHistory*>(modify->fix[ifix]);
    }
}

int PairEpcontact::add_law(const epc_law* law, bool owned) {
    for (std::size_t k = 0; k < laws_.size(); ++k)
        if (laws_[k] == law) return static_cast<int>(k);
    laws_.push_back(law);
    if (owned) owned_laws_.push_back(const_cast<epc_law*>(law));
    batches_.emplace_back();
    const std::string err = batches_.back().bind(law);
    if (!err.empty()) error->all(FLERR, "pair epcontact: " + err);
    return static_cast<int>(laws_.size() - 1);
}

void PairEpcontact::init_style() {
    if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
        error->all(FLERR, std::string("pair epcontact needs atom_style sphere (radius, rmass, omega, torque)"));
    if (force->newton_pair)
        error->all(FLERR, std::string("pair epcontact needs newton off: both atoms of a contact keep its history"));
    if (std::strcmp(update->unit_style, "si") != 0)
        error->all(FLERR, std::string("pair epcontact needs units si (the epcontact library works in SI), not ") +
                              update->unit_style);
    if (!comm->ghost_velocity)
        error->all(FLERR, std::string("pair epcontact needs comm_modify vel yes (ghost velocities)"));

    const int ntypes = atom->ntypes;
    if (!scene_mode_ && !laws_current_) {
        for (epc_law*& l : owned_laws_) epc_law_destroy(&l);
        owned_laws_.clear();
        laws_.clear();
        batches_.clear();
        for (int i = 1; i <= ntypes; ++i)
            for (int j = i; j <= ntypes; ++j) {
                LawSpec spec;
                if (spec_set_[i][j]) {
                    spec = specs_[i][j];
                } else {
                    const std::string err = mix_law_specs(specs_[i][i], specs_[j][j], spec);
                    if (!err.empty())
                        error->all(FLERR, "pair epcontact: pair_coeff " + std::to_string(i) + " " +
                                              std::to_string(j) + " not set and cannot be mixed: " + err);
                }
                epc_law* law = nullptr;
                const std::string err = create_law(spec, &law);
                if (!err.empty()) error->all(FLERR, "pair epcontact " + std::to_string(i) + " " + std::to_string(j) + ": " + err);
                law_index_[i][j] = law_index_[j][i] = add_law(law, true);
            }
        laws_current_ = true;
    }

    // History: the fix made at pair_coeff; now that the laws are known, its slot count and layout.
    int dnum = 0;
    std::vector<std::vector<int>> signs;
    std::vector<double> layout;
    for (std::size_t k = 0; k < batches_.size(); ++k) {
        const ContactBatch& b = batches_[k];
        dnum = std::max<int>(dnum, static_cast<int>(b.state_size));
        signs.push_back(b.swap_signs);
        int32_t id = 0;
        epc_law_id(b.law, &id);
        layout.insert(layout.end(), {static_cast<double>(id), static_cast<double>(b.effects),
                                     static_cast<double>(b.state_size)});
    }
    ensure_history();
    history_->set_layout(dnum, layout);
    history_->set_swap_signs(signs);

    // Cut-off of each type pair: r_i,max + r_j,max (a plain half list; the overlap test is exact per pair).
    std::vector<double> local(ntypes + 1, 0.0);
    type_radius_max_.assign(ntypes + 1, 0.0);
    for (int i = 0; i < atom->nlocal; ++i) local[atom->type[i]] = std::max(local[atom->type[i]], atom->radius[i]);
    MPI_Allreduce(local.data(), type_radius_max_.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
    if (radius_max_setting_ > 0.0)
        for (double& r : type_radius_max_) r = std::max(r, radius_max_setting_);

    neighbor->request(this, instance_me);
}

double PairEpcontact::init_one(int i, int j) {
    return type_radius_max_[i] + type_radius_max_[j];
}

void PairEpcontact::compute(int eflag, int vflag) {
    ev_init(eflag, vflag);
    // A second evaluation of the same configuration (setup of a run, run 0, after read_restart) must not advance
    // incremental state: zero increments make every effect's update idempotent (same forces, same state).
    const bool replay = update->setupflag || static_cast<long long>(update->ntimestep) == last_step_;
    last_step_ = update->ntimestep;
    const double dt = replay ? 0.0 : update->dt;

    double** x = atom->x;
    double** v = atom->v;
    double** f = atom->f;
    double** omega = atom->omega;
    double** torque = atom->torque;
    const double* radius = atom->radius;
    const double* rmass = atom->rmass;
    const int* type = atom->type;
    const tagint* tag = atom->tag;
    const int nlocal = atom->nlocal;

    for (ContactBatch& b : batches_) b.clear();
    history_->begin_pass();

    const int inum = list->inum;
    const int* ilist = list->ilist;
    const int* numneigh = list->numneigh;
    int** firstneigh = list->firstneigh;
    for (int ii = 0; ii < inum; ++ii) {
        const int i = ilist[ii];
        const int* jlist = firstneigh[i];
        const int jnum = numneigh[i];
        // Copies: the batch arrays written below are doubles too, so the compiler could not keep these in
        // registers across the loop by itself.
        const double xi[3] = {x[i][0], x[i][1], x[i][2]};
        const double radi = radius[i];
        const int* law_row = law_index_[type[i]].data();
        for (int jj = 0; jj < jnum; ++jj) {
            const int j = jlist[jj] & NEIGHMASK;
            const int law = law_row[type[j]];
            if (law < 0) continue;
            const double d[3] = {x[j][0] - xi[0], x[j][1] - xi[1], x[j][2] - xi[2]};
            const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            const double radsum = radi + radius[j];
            if (rsq >= radsum * radsum || rsq == 0.0) continue;
            const double r = std::sqrt(rsq);
            const double delta = radsum - r;
            const double rinv = 1.0 / r;
            const double n[3] = {d[0] * rinv, d[1] * rinv, d[2] * rinv};

            ContactBatch& b = batches_[law];
            const int64_t c = b.push();
            b.overlap[c] = delta;
            b.radius[c] = radius[i] * radius[j] / radsum;
            if (b.effects & EPC_EFFECT_DAMPING) {
                b.mass[c] = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
                const double dv[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
                b.rate[c] = dv[0] * n[0] + dv[1] * n[1] + dv[2] * n[2];
            }
            const double li = radius[i] - 0.5 * delta, lj = radius[j] - 0.5 * delta;
            b.lever_i[c] = li;
            b.lever_j[c] = lj;
            b.atom_i[c] = i;
            b.atom_j[c] = j;
            double* nc = &b.normal[3 * c];
            nc[0] = n[0];
            nc[1] = n[1];
            nc[2] = n[2];
            if (b.effects & EPC_EFFECT_TANGENTIAL) {
                double* ti = &b.tangential_increment[3 * c];
                const double arm_i[3] = {li * n[0], li * n[1], li * n[2]};
                const double arm_j[3] = {-lj * n[0], -lj * n[1], -lj * n[2]};
                double wi[3], wj[3];
                cross(omega[i], arm_i, wi);
                cross(omega[j], arm_j, wj);
                for (int k = 0; k < 3; ++k) ti[k] = ((v[i][k] + wi[k]) - (v[j][k] + wj[k])) * dt;
            }
            if (b.effects & EPC_EFFECT_ROLLING) {
                double* ri = &b.rotation_increment[3 * c];
                for (int k = 0; k < 3; ++k) ri[k] = (omega[i][k] - omega[j][k]) * dt;
            }
            if (b.state_size == 0) {
                // A law without state (bare Hertz, damping only) needs no history: no record, no look-up.
                b.record_i[c] = b.record_j[c] = -1;
                continue;
            }

            // History: atom i's record is the contact as evaluated here (i = body 1). If only j (local) has one
            // — it cannot happen between consistent steps, but is harmless — take it with the swap rule.
            bool added_i = false, added_j = false;
            b.record_i[c] = history_->find_or_add(i, static_cast<double>(tag[j]), law, added_i);
            b.record_j[c] = j < nlocal ? history_->find_or_add(j, static_cast<double>(tag[i]), law, added_j) : -1;
            double* s = &b.state[c * b.state_size];
            if (!added_i) {
                const double* hi = history_->state(i, b.record_i[c]);
                for (int64_t k = 0; k < b.state_size; ++k) s[k] = hi[k];
            } else if (j < nlocal && !added_j) {
                const double* hj = history_->state(j, b.record_j[c]);
                for (int64_t k = 0; k < b.state_size; ++k) s[k] = b.swap_signs[k] * hj[k];
            } else {
                for (int64_t k = 0; k < b.state_size; ++k) s[k] = 0.0;
            }
        }
    }

    for (ContactBatch& b : batches_) {
        const std::string err = b.evaluate();
        if (!err.empty()) error->one(FLERR, "pair epcontact: " + err);
        const bool tangential = (b.effects & EPC_EFFECT_TANGENTIAL) != 0;
        const bool rolling = (b.effects & EPC_EFFECT_ROLLING) != 0;
        for (int64_t c = 0; c < b.count; ++c) {
            const int i = b.atom_i[c], j = b.atom_j[c];
            const double* n = &b.normal[3 * c];
            const double fn = b.force[c];
            double fi[3] = {-fn * n[0], -fn * n[1], -fn * n[2]};
            double ti[3] = {0, 0, 0}, tj[3] = {0, 0, 0};
            if (tangential) {
                const double* ft = &b.tangential_force[3 * c];
                double nxf[3];
                cross(n, ft, nxf);
                for (int k = 0; k < 3; ++k) {
                    fi[k] += ft[k];
                    ti[k] = b.lever_i[c] * nxf[k];
                    tj[k] = b.lever_j[c] * nxf[k];
                }
            }
            if (rolling) {
                const double* mr = &b.rolling_torque[3 * c];
                for (int k = 0; k < 3; ++k) {
                    ti[k] += mr[k];
                    tj[k] -= mr[k];
                }
            }
            for (int k = 0; k < 3; ++k) {
                f[i][k] += fi[k];
                torque[i][k] += ti[k];
            }
            if (j < nlocal) {
                for (int k = 0; k < 3; ++k) {
                    f[j][k] -= fi[k];
                    torque[j][k] += tj[k];
                }
            }
            const double* s = &b.state[c * b.state_size];
            if (b.record_i[c] >= 0) {
                double* hi = history_->state(i, b.record_i[c]);
                for (int64_t k = 0; k < b.state_size; ++k) hi[k] = s[k];
            }
            if (b.record_j[c] >= 0) {
                double* hj = history_->state(j, b.record_j[c]);
                for (int64_t k = 0; k < b.state_size; ++k) hj[k] = b.swap_signs[k] * s[k];
            }
            if (evflag) {
                // ev_tally_xyz takes the force on i and x_i − x_j.
                const double* xi = atom->x[i];
                const double* xj = atom->x[j];
                ev_tally_xyz(i, j, nlocal, 0, 0.0, 0.0, fi[0], fi[1], fi[2], xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2]);
            }
        }
    }
    history_->end_pass(nlocal);
}

double PairEpcontact::memory_usage() {
    double bytes = Pair::memory_usage();
    for (const ContactBatch& b : batches_) bytes += (b.overlap.capacity() * 22.0 + b.state.capacity()) * sizeof(double);
    return bytes;
}

}  // namespace epc_lammps
