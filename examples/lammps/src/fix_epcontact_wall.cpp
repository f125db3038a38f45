#include "fix_epcontact_wall.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "law_spec.hpp"
#include "update.h"
#include "variable.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace epc_lammps {

namespace {
// An adhesive contact with the wall pulls at negative overlap, where this fix's per-atom history is not kept (it
// follows the overlap test of touching spheres): the wall takes no adhesion.
std::string refuse_adhesion(const ContactBatch& b) {
    if (b.effects & EPC_EFFECT_ADHESION)
        return "the adhesion effect is not supported on the wall (only between spheres, pair_style epcontact)";
    return "";
}
}  // namespace

FixEpcontactWall::FixEpcontactWall(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
    const std::string usage = "fix epcontact/wall: expected ID group epcontact/wall SIDE C0 LAW ... or "
                              "... SIDE C0 scene FILE WALL_MATERIAL NAME_1 .. NAME_n (SIDE: xlo xhi ylo yhi zlo zhi)";
    if (narg < 6) error->all(FLERR, usage);
    if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
        error->all(FLERR, std::string("fix epcontact/wall needs atom_style sphere"));
    const std::string side = arg[3];
    if (side.size() != 3 || side[0] < 'x' || side[0] > 'z' || (side.substr(1) != "lo" && side.substr(1) != "hi"))
        error->all(FLERR, "fix epcontact/wall: wall side '" + side + "': " + usage);
    axis_ = side[0] - 'x';
    side_ = side.substr(1) == "lo" ? 1.0 : -1.0;
    if (std::strncmp(arg[4], "v_", 2) == 0) {
        position_variable_ = arg[4] + 2;  // a moving wall: an equal-style variable, evaluated every step
    } else {
        char* end = nullptr;
        c0_ = std::strtod(arg[4], &end);
        if (!end || *end || !std::isfinite(c0_))
            error->all(FLERR, "fix epcontact/wall: " + side + " position " + arg[4] +
                                  " is neither a finite number nor v_name (an equal-style variable)");
    }

    const int ntypes = atom->ntypes;
    law_of_type_.assign(ntypes + 1, -1);
    std::vector<std::string> words(arg, arg + narg);
    if (words[5] == "scene") {
        if (narg != 8 + ntypes)
            error->all(FLERR, "fix epcontact/wall scene: expected FILE WALL_MATERIAL and " + std::to_string(ntypes) +
                                  " material names (NULL: no contact)");
        if (epc_scene_load_file(arg[6], &scene_) != EPC_OK)
            error->all(FLERR, std::string("fix epcontact/wall scene ") + arg[6] + ": " + epc_last_error());
        for (int t = 1; t <= ntypes; ++t) {
            if (words[7 + t] == "NULL") continue;
            const epc_law* law = nullptr;
            if (epc_scene_law(scene_, words[7 + t].c_str(), arg[7], &law) != EPC_OK)
                error->all(FLERR, "fix epcontact/wall scene: type " + std::to_string(t) + " (" + words[7 + t] +
                                      ") against " + arg[7] + ": " + epc_last_error());
            if (!law) continue;
            int index = -1;
            for (std::size_t k = 0; k < batches_.size(); ++k)
                if (batches_[k].law == law) index = static_cast<int>(k);
            if (index < 0) {
                batches_.emplace_back();
                std::string err = batches_.back().bind(law);
                if (err.empty()) err = refuse_adhesion(batches_.back());
                if (!err.empty()) error->all(FLERR, "fix epcontact/wall: " + err);
                index = static_cast<int>(batches_.size() - 1);
            }
            law_of_type_[t] = index;
        }
    } else {
        LawSpec spec;
        std::string err = parse_law_spec(words, 5, EPC_BODY_RIGID_FLAT, spec);
        if (err.empty()) err = create_law(spec, &owned_law_);
        if (!err.empty()) error->all(FLERR, "fix epcontact/wall: " + err);
        batches_.emplace_back();
        err = batches_.back().bind(owned_law_);
        if (err.empty()) err = refuse_adhesion(batches_.back());
        if (!err.empty()) error->all(FLERR, "fix epcontact/wall: " + err);
        std::fill(law_of_type_.begin() + 1, law_of_type_.end(), 0);
    }
    for (const ContactBatch& b : batches_) dnum_ = std::max<int>(dnum_, static_cast<int>(b.state_size));

    restart_peratom = 1;
    create_attribute = 1;
    maxexchange = width();
    vector_flag = 1;
    size_vector = 4;
    global_freq = 1;
    extvector = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
    for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixEpcontactWall::~FixEpcontactWall() {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
    epc_law_destroy(&owned_law_);
    epc_scene_destroy(&scene_);
}

int FixEpcontactWall::setmask() { return POST_FORCE; }

void FixEpcontactWall::init() {
    if (std::strcmp(update->unit_style, "si") != 0)
        error->all(FLERR, std::string("fix epcontact/wall needs units si (the epcontact library works in SI), not ") +
                              update->unit_style);
    if (!position_variable_.empty()) {
        position_index_ = input->variable->find(position_variable_.c_str());
        if (position_index_ < 0)
            error->all(FLERR, "fix epcontact/wall: position variable " + position_variable_ + " does not exist");
        if (!input->variable->equalstyle(position_index_))
            error->all(FLERR, "fix epcontact/wall: position variable " + position_variable_ +
                                  " is not an equal-style variable");
        position_step_ = -1;  // a new run: no previous position to take the velocity from
    }
}

// A moving wall's position, and its velocity along the axis as the backward difference of the positions of
// successive steps: exact for a wall that moves at constant speed, one step late where its speed changes.
void FixEpcontactWall::move_wall(bool replay) {
    wall_velocity_ = 0.0;
    if (position_variable_.empty()) return;
    const double c0 = input->variable->compute_equal(position_index_);
    if (!std::isfinite(c0))
        error->all(FLERR, "fix epcontact/wall: position variable " + position_variable_ + " gives " +
                              std::to_string(c0) + " at step " + std::to_string(update->ntimestep));
    const long long step = static_cast<long long>(update->ntimestep);
    if (replay) {
        wall_velocity_ = previous_velocity_;  // the same step evaluated again (setup of a run): same velocity
    } else {
        if (position_step_ == step - 1 && update->dt > 0.0) wall_velocity_ = (c0 - c0_) / update->dt;
        previous_velocity_ = wall_velocity_;
    }
    position_step_ = step;
    c0_ = c0;
}

void FixEpcontactWall::setup(int vflag) { post_force(vflag); }

void FixEpcontactWall::post_force(int) {
    const bool replay = update->setupflag || static_cast<long long>(update->ntimestep) == last_step_;
    last_step_ = update->ntimestep;
    const double dt = replay ? 0.0 : update->dt;
    move_wall(replay);
    double** x = atom->x;
    double** v = atom->v;
    double** f = atom->f;
    double** omega = atom->omega;
    double** torque = atom->torque;
    const double* radius = atom->radius;
    const double* rmass = atom->rmass;
    const int* type = atom->type;
    const int* mask = atom->mask;
    const int nlocal = atom->nlocal;
    double n[3] = {0.0, 0.0, 0.0};  // from the sphere to the wall
    n[axis_] = -side_;

    for (ContactBatch& b : batches_) b.clear();
    for (int i = 0; i < nlocal; ++i) {
        double* s = state(i);
        const int law = law_of_type_[type[i]];
        const double gap = side_ * (x[i][axis_] - c0_);  // centre to plane, > 0 on the spheres' side
        const double delta = radius[i] - gap;
        if (!(mask[i] & groupbit) || law < 0 || delta <= 0.0) {
            std::fill(s, s + width(), 0.0);  // separated: the next touch is a fresh contact
            continue;
        }
        ContactBatch& b = batches_[law];
        const int64_t c = b.push();
        b.overlap[c] = delta;
        b.radius[c] = radius[i];
        b.mass[c] = rmass[i];
        // velocities relative to the wall, which moves along its axis only
        const double vr[3] = {v[i][0] - (axis_ == 0 ? wall_velocity_ : 0.0), v[i][1] - (axis_ == 1 ? wall_velocity_ : 0.0),
                              v[i][2] - (axis_ == 2 ? wall_velocity_ : 0.0)};
        b.rate[c] = vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2];
        const double lever = radius[i] - delta;
        b.lever_i[c] = lever;
        b.atom_i[c] = i;
        const double arm[3] = {lever * n[0], lever * n[1], lever * n[2]};
        const double w[3] = {omega[i][1] * arm[2] - omega[i][2] * arm[1], omega[i][2] * arm[0] - omega[i][0] * arm[2],
                             omega[i][0] * arm[1] - omega[i][1] * arm[0]};
        for (int k = 0; k < 3; ++k) {
            b.normal[3 * c + k] = n[k];
            b.tangential_increment[3 * c + k] = (vr[k] + w[k]) * dt;
            b.rotation_increment[3 * c + k] = omega[i][k] * dt;
        }
        // s[0] = 1 marks a contact that existed last step; its state slots follow.
        for (int64_t k = 0; k < b.state_size; ++k) b.slot(c, k) = s[0] != 0.0 ? s[1 + k] : 0.0;
    }

    std::fill(wall_force_, wall_force_ + 4, 0.0);
    reduced_step_ = -1;  // a new evaluation (also a setup one at the same step): reduce again when asked
    for (ContactBatch& b : batches_) {
        const std::string err = b.evaluate();
        if (!err.empty()) error->one(FLERR, "fix epcontact/wall: " + err);
        const bool tangential = (b.effects & EPC_EFFECT_TANGENTIAL) != 0;
        const bool rolling = (b.effects & EPC_EFFECT_ROLLING) != 0;
        for (int64_t c = 0; c < b.count; ++c) {
            const int i = b.atom_i[c];
            const double fn = b.force[c];
            double fi[3] = {-fn * n[0], -fn * n[1], -fn * n[2]}, ti[3] = {0, 0, 0};
            if (tangential) {
                const double* ft = &b.tangential_force[3 * c];
                const double l = b.lever_i[c];
                fi[0] += ft[0];
                fi[1] += ft[1];
                fi[2] += ft[2];
                ti[0] = l * (n[1] * ft[2] - n[2] * ft[1]);
                ti[1] = l * (n[2] * ft[0] - n[0] * ft[2]);
                ti[2] = l * (n[0] * ft[1] - n[1] * ft[0]);
            }
            if (rolling)
                for (int k = 0; k < 3; ++k) ti[k] += b.rolling_torque[3 * c + k];
            for (int k = 0; k < 3; ++k) {
                f[i][k] += fi[k];
                torque[i][k] += ti[k];
                wall_force_[k] -= fi[k];
            }
            wall_force_[3] += 1.0;
            double* s = state(i);
            s[0] = 1.0;
            for (int64_t k = 0; k < b.state_size; ++k) s[1 + k] = b.slot(c, k);
        }
    }
}

double FixEpcontactWall::compute_vector(int n) {
    if (reduced_step_ != static_cast<long long>(update->ntimestep)) {
        MPI_Allreduce(wall_force_, wall_force_all_, 4, MPI_DOUBLE, MPI_SUM, world);
        reduced_step_ = update->ntimestep;
    }
    return wall_force_all_[n];
}

void FixEpcontactWall::grow_arrays(int nmax) {
    if (state_.size() < static_cast<std::size_t>(nmax) * width()) state_.resize(static_cast<std::size_t>(nmax) * width(), 0.0);
}

void FixEpcontactWall::copy_arrays(int i, int j, int) { std::copy(state(i), state(i) + width(), state(j)); }

void FixEpcontactWall::set_arrays(int i) { std::fill(state(i), state(i) + width(), 0.0); }

int FixEpcontactWall::pack_exchange(int i, double* buf) {
    std::copy(state(i), state(i) + width(), buf);
    return width();
}

int FixEpcontactWall::unpack_exchange(int nlocal, double* buf) {
    std::copy(buf, buf + width(), state(nlocal));
    return width();
}

int FixEpcontactWall::pack_restart(int i, double* buf) {
    buf[0] = width() + 1;
    std::copy(state(i), state(i) + width(), buf + 1);
    return width() + 1;
}

void FixEpcontactWall::unpack_restart(int nlocal, int nth) {
    double** extra = atom->extra;
    int m = 0;
    for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
    if (static_cast<int>(extra[nlocal][m]) != width() + 1)
        error->one(FLERR, std::string("fix epcontact/wall: the restart file holds a history of another size"));
    std::copy(extra[nlocal] + m + 1, extra[nlocal] + m + 1 + width(), state(nlocal));
}

}  // namespace epc_lammps
