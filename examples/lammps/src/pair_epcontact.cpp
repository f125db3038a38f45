#include "pair_epcontact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_epcontact_history.hpp"
#include "neigh_history_access.hpp"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "type_range.hpp"
#include "update.h"
#include "utils.h"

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
    single_enable = 1;
    restartinfo = 0;  // pair_style/pair_coeff are given again after read_restart; the history fix is restored
    no_virial_fdotr_compute = 1;
    finitecutflag = 1;
    nondefault_history_transfer = 1;  // transfer_history applies each law's swap signs
}

PairEpcontact::~PairEpcontact() {
    if (allocated) {
        memory->destroy(setflag);
        memory->destroy(cutsq);
    }
    delete[] svector;
    for (epc_law*& l : owned_laws_) epc_law_destroy(&l);
    epc_scene_destroy(&scene_);
    // The fixes are ours: LAMMPS deletes the pair style when another replaces it (or at exit, after the fixes).
    if (modify->nfix) {
        if (history_ && modify->find_fix(history_.fix()->id) >= 0) modify->delete_fix(history_.fix()->id);
        if (modify->find_fix(FixEpcontactHistory::fix_id) >= 0) modify->delete_fix(FixEpcontactHistory::fix_id);
    }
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

namespace {

std::string format_number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

// A finite number > 0, or an error naming the setting.
double positive_setting(LAMMPS_NS::Error* error, const char* what, const char* text) {
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    if (!end || *end || !(value > 0.0) || !std::isfinite(value))
        error->all(FLERR, std::string("pair_style epcontact: ") + what + " must be a finite number > 0, got " + text);
    return value;
}

}  // namespace

void PairEpcontact::settings(int narg, char** arg) {
    radius_max_setting_ = 0.0;
    impact_velocity_setting_ = 0.0;
    int k = 0;
    if (k < narg && std::strcmp(arg[k], "impact_velocity") != 0) radius_max_setting_ = positive_setting(error, "R_max", arg[k++]);
    if (k < narg && std::strcmp(arg[k], "impact_velocity") == 0) {
        if (k + 1 >= narg) error->all(FLERR, std::string("pair_style epcontact: impact_velocity needs a value (m/s)"));
        impact_velocity_setting_ = positive_setting(error, "impact_velocity", arg[k + 1]);
        k += 2;
    }
    if (k != narg)
        error->all(FLERR, std::string("pair_style epcontact: expected [R_max] [impact_velocity V], got ") + arg[k]);
}

void PairEpcontact::coeff(int narg, char** arg) {
    if (narg < 3) error->all(FLERR, std::string("pair_coeff epcontact: expected I J LAW ... or * * scene FILE NAMES"));
    if (!allocated) allocate();
    ensure_diagnostics();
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
        single_batches_.clear();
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

void PairEpcontact::ensure_diagnostics() {
    // The diagnostics fix, with a fixed ID and style, so that thermo can name it (f_EPCONTACT_HISTORY[k]) as soon
    // as the pair coefficients are given.
    if (modify->find_fix(FixEpcontactHistory::fix_id) < 0)
        modify->add_fix(std::string(FixEpcontactHistory::fix_id) + " all " + FixEpcontactHistory::style_name, 1);
}

void PairEpcontact::ensure_history(int size_history) {
    // The ID names the layout (per law index: law id, effects, state size; FNV-1a): the restart data of another
    // layout, under another ID, is then never read as this one's.
    uint64_t hash = 1469598103934665603ull;
    auto mix = [&hash](int64_t v) {
        for (int k = 0; k < 8; ++k) {
            hash ^= static_cast<uint64_t>(v >> (8 * k)) & 0xff;
            hash *= 1099511628211ull;
        }
    };
    mix(size_history);
    for (const ContactBatch& b : batches_) {
        int32_t id = 0;
        epc_law_id(b.law, &id);
        mix(id);
        mix(b.effects);
        mix(b.state_size);
    }
    char id[64];
    std::snprintf(id, sizeof(id), "EPCONTACT_NEIGH_HISTORY_%08x", static_cast<unsigned>(hash ^ (hash >> 32)));
    // Pair coefficients changed between runs (another layout), or newton did (the fix takes its communication
    // pattern from newton at creation): a new fix; the contacts start afresh.
    if (history_ && (std::strcmp(history_.fix()->id, id) != 0 || history_newton_ != force->newton_pair)) {
        if (comm->me == 0 && history_newton_ != force->newton_pair)
            error->warning(FLERR, std::string("pair epcontact: newton changed between runs; contacts start afresh"));
        modify->delete_fix(history_.fix()->id);
        history_ = NeighHistoryView();
    }
    size_history_ = size_history;
    if (size_history == 0) return;
    if (modify->find_fix(id) < 0) modify->add_fix(std::string(id) + " all NEIGH_HISTORY " + std::to_string(size_history), 1);
    const std::string err = history_.bind(modify->fix[modify->find_fix(id)], this);
    if (!err.empty()) error->all(FLERR, "pair epcontact: " + err);
    history_newton_ = force->newton_pair;
    // This LAMMPS's FixNeighHistory::write_restart (its global restart record, empty) re-runs pre_exchange to
    // bring the per-atom history up to date; the write_restart command calls it after its own exchange and
    // borders, when the list's ghost indices name other atoms, so contacts across periodic or rank boundaries
    // got other partners' history. fix EPCONTACT_HISTORY takes that record's place and refreshes only during a
    // run (restart every N); after a run, post_run has already refreshed it, with the list still valid.
    history_.fix()->restart_global = 0;
}

int PairEpcontact::add_law(const epc_law* law, bool owned) {
    for (std::size_t k = 0; k < laws_.size(); ++k)
        if (laws_[k] == law) return static_cast<int>(k);
    laws_.push_back(law);
    if (owned) owned_laws_.push_back(const_cast<epc_law*>(law));
    batches_.emplace_back();
    single_batches_.emplace_back();
    std::string err = batches_.back().bind(law);
    if (err.empty()) err = single_batches_.back().bind(law);
    if (!err.empty()) error->all(FLERR, "pair epcontact: " + err);
    single_batches_.back().with_branch = true;
    return static_cast<int>(laws_.size() - 1);
}

void PairEpcontact::init_style() {
    if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
        error->all(FLERR, std::string("pair epcontact needs atom_style sphere (radius, rmass, omega, torque)"));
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
        single_batches_.clear();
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

    // History: LAMMPS's per-neighbour history, [law tag, state] per neighbour, if any law has state.
    int state_max = 0;
    for (const ContactBatch& b : batches_) state_max = std::max<int>(state_max, static_cast<int>(b.state_size));
    ensure_history(state_max > 0 ? history_header + state_max : 0);
    if (comm->me == 0 && !batches_.empty()) {
        // The names of single()'s extra values (compute pair/local pN) for each law.
        std::string names = "pair epcontact: compute pair/local p1 normal force, p2 overlap, p3 branch, p4-p6 "
                            "tangential force";
        for (int i = 1; i <= ntypes; ++i)
            for (int j = i; j <= ntypes; ++j) {
                const int law = law_index_[i][j];
                if (law < 0 || batches_[law].state_size == 0) continue;
                names += "; types " + std::to_string(i) + " " + std::to_string(j) + ":";
                for (int64_t k = 0; k < batches_[law].state_size; ++k) {
                    const char* name = nullptr;
                    epc_law_state_slot_name(batches_[law].law, k, &name);
                    names += " p" + std::to_string(7 + k) + " " + (name ? name : "?");
                }
            }
        utils::logmesg(lmp, names + "\n");
    }
    single_extra = 6 + state_max;
    delete[] svector;
    svector = new double[single_extra];

    check_time_step();

    // Cut-off of each type pair: r_i,max + r_j,max (a plain half list; the overlap test is exact per pair).
    std::vector<double> local(ntypes + 1, 0.0);
    type_radius_max_.assign(ntypes + 1, 0.0);
    for (int i = 0; i < atom->nlocal; ++i) local[atom->type[i]] = std::max(local[atom->type[i]], atom->radius[i]);
    MPI_Allreduce(local.data(), type_radius_max_.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
    if (radius_max_setting_ > 0.0)
        for (double& r : type_radius_max_) r = std::max(r, radius_max_setting_);
    adhesion_reach();

    // A size list (cut-off r_i + r_j + skin per pair) with history: LAMMPS marks the pairs that touch at each
    // build, and fix NEIGH_HISTORY hands them their history.
    const int irequest = neighbor->request(this, instance_me);
    const std::string err = request_size_history(neighbor, irequest, this, static_cast<bool>(history_));
    if (!err.empty()) error->all(FLERR, "pair epcontact: " + err);
}

// The run's timestep against each law's suggestion (epc_law_time_step) for the smallest radius and the smallest
// density of the two types (both give the shortest times) at the impact velocity: the pair_style setting, else
// twice the largest atom speed at the start of the run (two atoms meeting head-on). A warning, not an error: the
// user may know better (e.g. no impact ever reaches that speed).
void PairEpcontact::check_time_step() {
    const int ntypes = atom->ntypes;
    std::vector<double> local(2 * (ntypes + 1), HUGE_VAL), smallest(2 * (ntypes + 1));
    double speed = 0.0;
    for (int i = 0; i < atom->nlocal; ++i) {
        const int t = atom->type[i];
        const double r = atom->radius[i];
        if (!(r > 0.0)) continue;
        local[2 * t] = std::min(local[2 * t], r);
        local[2 * t + 1] = std::min(local[2 * t + 1], atom->rmass[i] / (4.0 / 3.0 * M_PI * r * r * r));
        const double* v = atom->v[i];
        speed = std::max(speed, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
    MPI_Allreduce(local.data(), smallest.data(), 2 * (ntypes + 1), MPI_DOUBLE, MPI_MIN, world);
    double largest_speed = 0.0;
    MPI_Allreduce(&speed, &largest_speed, 1, MPI_DOUBLE, MPI_MAX, world);
    const double velocity = impact_velocity_setting_ > 0.0 ? impact_velocity_setting_ : 2.0 * largest_speed;
    if (comm->me != 0 || !(velocity > 0.0)) return;
    auto text = [](double value) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.4g", value);
        return std::string(buffer);
    };
    for (int i = 1; i <= ntypes; ++i)
        for (int j = i; j <= ntypes; ++j) {
            const int law = law_index_[i][j];
            const double radius = std::min(smallest[2 * i], smallest[2 * j]);
            const double density = std::min(smallest[2 * i + 1], smallest[2 * j + 1]);
            if (law < 0 || !std::isfinite(radius) || !std::isfinite(density)) continue;
            epc_time_step t{};
            t.struct_size = sizeof t;
            if (epc_law_time_step(batches_[law].law, radius, density, velocity, &t) != EPC_OK) {
                error->warning(FLERR, "pair epcontact " + std::to_string(i) + " " + std::to_string(j) +
                                          ": no time step suggestion: " + epc_last_error());
                continue;
            }
            if (update->dt > t.time_step)
                error->warning(FLERR, "pair epcontact " + std::to_string(i) + " " + std::to_string(j) + ": timestep " +
                                          text(update->dt) + " s is above the suggested " + text(t.time_step) +
                                          " s = min(0.2 Rayleigh time " + text(t.rayleigh_time) +
                                          " s, contact time " + text(t.contact_time) + " s / 50) at " +
                                          text(velocity) + " m/s and radius " + text(radius) + " m");
        }
}

double PairEpcontact::init_one(int i, int j) {
    return type_radius_max_[i] + type_radius_max_[j] + reach_[i][j];
}

// Adhesive laws: a JKR contact keeps pulling at negative overlap, its neck, down to the overlap where the library
// lets it go (adhesion_attached = 0). The contact keeps its history there: beyond_contact tells fix NEIGH_HISTORY
// to hand the history to every listed pair whose partner held it, not only to the pairs the list build found
// touching (r < r_i + r_j), and the contact loop drops it only when the library says it let go. LAMMPS's size list
// holds the pairs within r_i + r_j + skin at each build, so a contact stays listed (and its history with it) as long
// as its neck is shorter than the skin: checked here for the elastic neck of the largest spheres, and at every step
// for each attached contact (a yielded contact's neck may be longer, on its unloading radius).
// The elastic neck (Johnson, Kendall & Roberts 1971; docs/physics.md): δ_f = −(3/4)(π² w² R*/E*²)^{1/3}. Written with
// Tabor's μ = (R* w²/(E*² z0³))^{1/3} that the library reports (epc_law_scales, z0 = 0.4 nm), w² R*/E*² = μ³ z0³ and
// |δ_f| = (3/4) π^{2/3} μ z0: the same for a law from pair coefficients or from a scene, without reading its Γ.
// DMT has no neck (its contact ends at u = 0).
void PairEpcontact::adhesion_reach() {
    const int ntypes = atom->ntypes;
    reach_.assign(ntypes + 1, std::vector<double>(ntypes + 1, 0.0));
    bool adhesive = false;
    for (int i = 1; i <= ntypes; ++i)
        for (int j = i; j <= ntypes; ++j) {
            const int law = law_index_[i][j];
            if (law < 0 || !(batches_[law].effects & EPC_EFFECT_ADHESION)) continue;
            adhesive = true;
            const double ri = type_radius_max_[i], rj = type_radius_max_[j];
            if (!(ri > 0.0 && rj > 0.0)) continue;  // no atom of the type yet: nothing to reach
            epc_law_scales scales{};
            scales.struct_size = sizeof scales;
            if (epc_law_scales_get(batches_[law].law, ri * rj / (ri + rj), &scales) != EPC_OK)
                error->all(FLERR, "pair epcontact " + std::to_string(i) + " " + std::to_string(j) + ": " + epc_last_error());
            constexpr double z0 = 0.4e-9;  // the Tabor number's z0 (epcontact.h, epc_law_scales.tabor_number)
            const double reach = 0.75 * std::cbrt(M_PI * M_PI) * scales.tabor_number * z0;
            reach_[i][j] = reach_[j][i] = reach;
            if (neighbor->skin < reach)
                error->all(FLERR, "pair epcontact " + std::to_string(i) + " " + std::to_string(j) +
                                      ": the adhesive neck reaches " + format_number(reach) +
                                      " m below zero overlap, beyond the neighbour skin " +
                                      format_number(neighbor->skin) +
                                      " m: a contact would lose its history there; use neighbor with a skin >= " +
                                      format_number(reach) + " m");
        }
    beyond_contact = adhesive ? 1 : 0;
}

// An adhesive contact the library still holds at overlap δ < −skin may leave the neighbour list at the next build
// (adhesion_reach): stop rather than lose its history.
void PairEpcontact::neck_beyond_skin(int i, int j, double overlap) {
    error->one(FLERR, "pair epcontact: the adhesive contact of atoms " + std::to_string(atom->tag[i]) + " and " +
                          std::to_string(atom->tag[j]) + " still holds at overlap " + format_number(overlap) +
                          " m, beyond the neighbour skin " + format_number(neighbor->skin) +
                          " m (a yielded contact's neck is longer than the elastic one): use a larger neighbor skin");
}

namespace {

// The per-atom arrays the contact loop reads and writes, loaded once per evaluation.
struct AtomArrays {
    double **x, **v, **omega, **f, **torque;
    const double *radius, *rmass;
    explicit AtomArrays(const Atom* atom)
        : x(atom->x), v(atom->v), omega(atom->omega), f(atom->f), torque(atom->torque), radius(atom->radius),
          rmass(atom->rmass) {}
};

constexpr int32_t all_effects = EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING;

// Fills the inputs of contact c (atoms i, j; d = x_j − x_i, r = |d|) in the geometry of pair_epcontact.hpp that
// the effects in `Effects` need (the contact's law may need fewer: the rest is ignored); dt = 0 for an evaluation
// that must not advance the state. Effects is a template argument so that the contact loop has no test of it.
template <int32_t Effects>
[[gnu::always_inline]] inline void gather(const AtomArrays& at, const ContactBatch::Arrays& a, int64_t c, int i, int j,
                                          double delta, double rinv, const double* d, double dt) {
    const double n[3] = {d[0] * rinv, d[1] * rinv, d[2] * rinv};
    const double ri = at.radius[i], rj = at.radius[j];
    a.overlap[c] = delta;
    a.radius[c] = ri * rj / (ri + rj);
    if constexpr ((Effects & EPC_EFFECT_DAMPING) != 0) {
        a.mass[c] = at.rmass[i] * at.rmass[j] / (at.rmass[i] + at.rmass[j]);
        const double* vi = at.v[i];
        const double* vj = at.v[j];
        a.rate[c] = (vi[0] - vj[0]) * n[0] + (vi[1] - vj[1]) * n[1] + (vi[2] - vj[2]) * n[2];
    }
    a.atom_i[c] = i;
    a.atom_j[c] = j;
    double* nc = &a.normal[3 * c];
    nc[0] = n[0];
    nc[1] = n[1];
    nc[2] = n[2];
    if constexpr ((Effects & EPC_EFFECT_TANGENTIAL) != 0) {
        // c_i − c_j = v_i − v_j + ω_i × (ℓ_i n) + ω_j × (ℓ_j n) = v_i − v_j + (ℓ_i ω_i + ℓ_j ω_j) × n
        const double li = ri - 0.5 * delta, lj = rj - 0.5 * delta;
        a.lever_i[c] = li;
        a.lever_j[c] = lj;
        const double* vi = at.v[i];
        const double* vj = at.v[j];
        const double* wi = at.omega[i];
        const double* wj = at.omega[j];
        const double w[3] = {li * wi[0] + lj * wj[0], li * wi[1] + lj * wj[1], li * wi[2] + lj * wj[2]};
        double wxn[3];
        cross(w, n, wxn);
        double* ti = &a.tangential_increment[3 * c];
        for (int k = 0; k < 3; ++k) ti[k] = (vi[k] - vj[k] + wxn[k]) * dt;
    }
    if constexpr ((Effects & EPC_EFFECT_ROLLING) != 0) {
        double* rot = &a.rotation_increment[3 * c];
        for (int k = 0; k < 3; ++k) rot[k] = (at.omega[i][k] - at.omega[j][k]) * dt;
    }
}

// Copies n state slots between a contact's history (adjacent doubles) and its SoA slots (`stride` apart). A law
// keeps a handful: a switch beats a loop of unknown length (measured ~10% of the adapter's instructions for Hertz
// with friction and damping).
[[gnu::always_inline]] inline void slots_in(double* soa, int64_t stride, const double* h, int64_t n) {
    switch (n) {
        case 6: soa[5 * stride] = h[5]; [[fallthrough]];
        case 5: soa[4 * stride] = h[4]; [[fallthrough]];
        case 4: soa[3 * stride] = h[3]; [[fallthrough]];
        case 3: soa[2 * stride] = h[2]; [[fallthrough]];
        case 2: soa[stride] = h[1]; [[fallthrough]];
        case 1: soa[0] = h[0]; [[fallthrough]];
        case 0: return;
        default:
            for (int64_t k = 0; k < n; ++k) soa[k * stride] = h[k];
    }
}
[[gnu::always_inline]] inline void slots_out(double* h, const double* soa, int64_t stride, int64_t n) {
    switch (n) {
        case 6: h[5] = soa[5 * stride]; [[fallthrough]];
        case 5: h[4] = soa[4 * stride]; [[fallthrough]];
        case 4: h[3] = soa[3 * stride]; [[fallthrough]];
        case 3: h[2] = soa[2 * stride]; [[fallthrough]];
        case 2: h[1] = soa[stride]; [[fallthrough]];
        case 1: h[0] = soa[0]; [[fallthrough]];
        case 0: return;
        default:
            for (int64_t k = 0; k < n; ++k) h[k] = soa[k * stride];
    }
}

// Adds contact c's force and torques to atom i and (both) atom j; returns the force on i.
template <int32_t Effects>
[[gnu::always_inline]] inline void scatter(const AtomArrays& at, const ContactBatch::Arrays& a, int64_t c, bool both,
                                           double* fi) {
    const int i = a.atom_i[c], j = a.atom_j[c];
    const double* n = &a.normal[3 * c];
    const double fn = a.force[c];
    fi[0] = -fn * n[0];
    fi[1] = -fn * n[1];
    fi[2] = -fn * n[2];
    if constexpr ((Effects & (EPC_EFFECT_TANGENTIAL | EPC_EFFECT_ROLLING)) != 0) {
        double* ti = at.torque[i];
        double* tj = at.torque[j];
        if constexpr ((Effects & EPC_EFFECT_TANGENTIAL) != 0) {
            const double* ft = &a.tangential_force[3 * c];
            double nxf[3];
            cross(n, ft, nxf);
            const double li = a.lever_i[c], lj = a.lever_j[c];
            for (int k = 0; k < 3; ++k) {
                fi[k] += ft[k];
                ti[k] += li * nxf[k];
                if (both) tj[k] += lj * nxf[k];
            }
        }
        if constexpr ((Effects & EPC_EFFECT_ROLLING) != 0) {
            const double* mr = &a.rolling_torque[3 * c];
            for (int k = 0; k < 3; ++k) {
                ti[k] += mr[k];
                if (both) tj[k] -= mr[k];
            }
        }
    }
    double* f_i = at.f[i];
    for (int k = 0; k < 3; ++k) f_i[k] += fi[k];
    if (both) {
        double* f_j = at.f[j];
        for (int k = 0; k < 3; ++k) f_j[k] -= fi[k];
    }
}

}  // namespace

// Gauss–Legendre, 6 nodes on [0, 1] (Abramowitz & Stegun, table 25.4): nodes t_k and weights w_k.
constexpr int gauss_nodes = 6;
constexpr double gauss_t[gauss_nodes] = {
    0.5 * (1 - 0.9324695142031521), 0.5 * (1 - 0.6612093864662645), 0.5 * (1 - 0.2386191860831969),
    0.5 * (1 + 0.2386191860831969), 0.5 * (1 + 0.6612093864662645), 0.5 * (1 + 0.9324695142031521)};
constexpr double gauss_w[gauss_nodes] = {0.5 * 0.1713244923791704, 0.5 * 0.3607615730481386,
                                         0.5 * 0.4679139345726910, 0.5 * 0.4679139345726910,
                                         0.5 * 0.3607615730481386, 0.5 * 0.1713244923791704};
constexpr int residual_iterations = 4;

// The elastic energy stored in each contact of `b` (its count contacts, states as the update left them): the
// work the contact gives back if it unloads now, U = ∫ from δ_0 to δ of F_u(s) ds, with F_u the law's own
// unloading curve from the present state — the library's normal force (and stiffness k = dF/dδ) at overlap s < δ
// from a copy of the state, rate and increments zero (no dashpot, the spring not advanced): one jump down the
// unloading branch, which for the laws' unloading curves (functions of the state at the turn) is the whole path.
// δ_0, where F_u reaches 0 (the plastic residual overlap; 0 for an elastic law): for a power law F_u = c (s − δ_0)^p
// the ratio u = F/k = (s − δ_0)/p is linear in s, so the secant of u through two points on the curve meets 0 at δ_0
// exactly; it is refined on points halfway to the estimate (a point where F ≤ 0 bisects instead). The first point
// lies just below δ: at δ itself a contact at its largest overlap is on its loading branch. The integral by
// Gauss–Legendre in t with s = δ_0 + (δ − δ_0) t², which turns a Hertzian unloading curve k (s − δ_0)^{3/2} into
// 2 k (δ − δ_0)^{5/2} t⁴, integrated exactly. For Hertz this is (8/15) E* √R* δ^{5/2}, for Thornton's unloading
// (Hertz about R_p) (2/5) F (δ − δ_p). Dissipated work (plasticity, dashpot, friction) is not stored, and the
// tangential spring's energy is not included (the library does not expose its stiffness).
void PairEpcontact::stored_energy(ContactBatch& b, double* energy) {
    const int64_t n = b.count, ns = b.state_size;
    ContactBatch& p = probe_;
    if (p.law != b.law) {
        const std::string err = p.bind(b.law);
        if (!err.empty()) error->one(FLERR, "pair epcontact: " + err);
        p.with_stiffness = true;
    }
    p.clear();
    p.grow(n);
    p.count = n;
    const bool damped = (b.effects & EPC_EFFECT_DAMPING) != 0;
    for (int64_t c = 0; c < n; ++c) {
        p.radius[c] = b.radius[c];
        p.mass[c] = damped ? b.mass[c] : 1.0;
        p.rate[c] = 0.0;
        for (int k = 0; k < 3; ++k) {
            p.normal[3 * c + k] = b.normal[3 * c + k];
            p.tangential_increment[3 * c + k] = 0.0;
            p.rotation_increment[3 * c + k] = 0.0;
        }
    }
    auto force_at = [&](auto overlap_of) {
        for (int64_t c = 0; c < n; ++c) {
            p.overlap[c] = overlap_of(c);
            for (int64_t k = 0; k < ns; ++k) p.slot(c, k) = b.slot(c, k);
        }
        const std::string err = p.evaluate();
        if (!err.empty()) error->one(FLERR, "pair epcontact energy: " + err);
    };
    // Per contact: the two latest points on the curve (s1 > s2, their u), the largest point known below the curve
    // (low, F ≤ 0) and the estimate of δ_0 (root).
    work_.resize(5 * static_cast<std::size_t>(n));
    double *s1 = work_.data(), *u1 = s1 + n, *s2 = u1 + n, *u2 = s2 + n, *root = u2 + n;
    low_.assign(n, 0.0);
    const double below = 1.0 - 0x1p-30;
    force_at([&](int64_t c) { return b.overlap[c] * below; });
    for (int64_t c = 0; c < n; ++c) {
        s1[c] = p.overlap[c];
        const bool on_curve = p.force[c] > 0.0 && p.stiffness[c] > 0.0;
        u1[c] = on_curve ? p.force[c] / p.stiffness[c] : 0.0;
        root[c] = on_curve ? std::fmax(s1[c] - 1.5 * u1[c], 0.0) : b.overlap[c];  // the Hertzian guess
        s2[c] = on_curve ? s1[c] - 0.5 * u1[c] : s1[c];
        u2[c] = u1[c];
    }
    for (int it = 0; it <= residual_iterations; ++it) {
        // the first pass evaluates s2; the next ones halfway between the latest point and the estimate
        force_at([&](int64_t c) { return it == 0 ? s2[c] : 0.5 * (root[c] + s2[c]); });
        for (int64_t c = 0; c < n; ++c) {
            const double s = p.overlap[c];
            if (!(s < s1[c])) continue;  // no curve (F(δ) ≤ 0): nothing stored
            if (p.force[c] > 0.0 && p.stiffness[c] > 0.0) {
                if (it > 0) {
                    s1[c] = s2[c];
                    u1[c] = u2[c];
                }
                s2[c] = s;
                u2[c] = p.force[c] / p.stiffness[c];
                const double slope = (u1[c] - u2[c]) / (s1[c] - s2[c]);
                double estimate = slope > 0.0 ? s2[c] - u2[c] / slope : root[c];
                if (!(estimate < s2[c])) estimate = 0.5 * (low_[c] + s2[c]);
                root[c] = std::fmax(estimate, low_[c]);  // δ_0 ≥ low, where F ≤ 0
            } else {  // below the curve: δ_0 lies between here and the latest point
                low_[c] = std::fmax(low_[c], s);
                root[c] = 0.5 * (low_[c] + s2[c]);
                if (it == 0) s2[c] = s1[c];
            }
        }
    }
    for (int64_t c = 0; c < n; ++c) energy[c] = 0.0;
    for (int q = 0; q < gauss_nodes; ++q) {
        const double t = gauss_t[q];
        force_at([&](int64_t c) { return root[c] + (b.overlap[c] - root[c]) * t * t; });
        for (int64_t c = 0; c < n; ++c)
            energy[c] += gauss_w[q] * std::fmax(p.force[c], 0.0) * 2.0 * (b.overlap[c] - root[c]) * t;
    }
}

// The contacts of one law gathered so far (at most block_contacts): evaluated, their forces and torques added to
// the atoms, their states written back to the history; the law's block is then empty.
template <int32_t Effects>
void PairEpcontact::scatter_block(int law, bool newton) {
    ContactBatch& b = batches_[law];
    const ContactBatch::Arrays& a = arrays_[law];
    const AtomArrays at(atom);
    double** x = at.x;
    const int nlocal = atom->nlocal;
    const int64_t ns = b.state_size;
    const double tag = static_cast<double>(law + 1);
    if (eflag_either) stored_energy(b, energy_.data());
    for (int64_t c = 0; c < b.count; ++c) {
        const int j = a.atom_j[c];
        double fi[3];
        scatter<Effects>(at, a, c, newton || j < nlocal, fi);
        if (ns > 0) {
            double* h = a.history[c];
            if constexpr ((Effects & EPC_EFFECT_ADHESION) != 0) {
                // At δ ≤ 0 the contact exists only while the library holds it (its neck): once it lets go the
                // next touch is a fresh contact, as for the other laws at δ ≤ 0.
                const bool attached = a.state[b.attached_slot * a.state_stride + c] != 0.0;
                if (!(a.overlap[c] > 0.0) && !attached) {
                    *a.touch[c] = 0;
                    std::fill(h, h + size_history_, 0.0);
                    continue;  // its force is 0: nothing to add
                }
                if (attached && a.overlap[c] < -skin_) neck_beyond_skin(a.atom_i[c], j, a.overlap[c]);
            }
            h[0] = tag;
            slots_out(h + history_header, a.state + c, a.state_stride, ns);
        }
        if (evflag) {
            // ev_tally_xyz takes the force on i and x_i − x_j.
            const int i = a.atom_i[c];
            ev_tally_xyz(i, j, nlocal, newton, eflag_either ? energy_[c] : 0.0, 0.0, fi[0], fi[1], fi[2],
                         x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]);
        }
    }
    b.clear();
}

void PairEpcontact::flush(int law, bool newton) {
    const std::string err = batches_[law].evaluate();
    if (!err.empty()) error->one(FLERR, "pair epcontact: " + err);
    if (batches_[law].effects & EPC_EFFECT_ADHESION)
        return scatter_block<all_effects | EPC_EFFECT_ADHESION>(law, newton);
    switch (batches_[law].effects & all_effects) {
        case 0: return scatter_block<0>(law, newton);
        case EPC_EFFECT_DAMPING: return scatter_block<EPC_EFFECT_DAMPING>(law, newton);
        case EPC_EFFECT_TANGENTIAL: return scatter_block<EPC_EFFECT_TANGENTIAL>(law, newton);
        case EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL:
            return scatter_block<EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL>(law, newton);
        default: return scatter_block<all_effects>(law, newton);  // rolling: the few torque terms are cheap
    }
}

// The neighbour loop: the contacts of each law are gathered into its block; a full block is evaluated and
// scattered at once (flush), so that its arrays are still in cache when the library and the scatter read them.
// Effects: the union of the laws' effects (the inputs the gather fills).
template <int32_t Effects>
void PairEpcontact::contact_loop(double dt, bool newton) {
    const AtomArrays at(atom);
    double** x = at.x;
    const double* radius = at.radius;
    const int* type = atom->type;
    int** firstflag = history_ ? history_.firstflag() : nullptr;
    double** firstvalue = history_ ? history_.firstvalue() : nullptr;
    const int dnum = size_history_;
    const int inum = list->inum;
    const int* ilist = list->ilist;
    const int* numneigh = list->numneigh;
    int** firstneigh = list->firstneigh;
    for (int ii = 0; ii < inum; ++ii) {
        const int i = ilist[ii];
        const int* jlist = firstneigh[i];
        const int jnum = numneigh[i];
        int* touch = firstflag ? firstflag[i] : nullptr;
        double* all_history = firstvalue ? firstvalue[i] : nullptr;
        const double xi[3] = {x[i][0], x[i][1], x[i][2]};
        const double radi = radius[i];
        const int* law_row = law_index_[type[i]].data();
        for (int jj = 0; jj < jnum; ++jj) {
            const int j = jlist[jj] & NEIGHMASK;
            const int law = law_row[type[j]];
            const double d[3] = {x[j][0] - xi[0], x[j][1] - xi[1], x[j][2] - xi[2]};
            const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            const double radsum = radi + radius[j];
            // Apart (δ ≤ 0): a contact only if it is an adhesive one that its history says exists (its neck); the
            // library decides whether it still holds.
            bool apart = rsq >= radsum * radsum;
            if constexpr ((Effects & EPC_EFFECT_ADHESION) != 0)
                apart = apart && !(law >= 0 && touch && touch[jj] && all_history[jj * dnum] == law + 1 &&
                                   (batches_[law].effects & EPC_EFFECT_ADHESION));
            if (law < 0 || apart || rsq == 0.0) {
                if (touch && touch[jj]) {  // the contact opened: the next touch is a fresh contact
                    touch[jj] = 0;
                    all_history[jj * dnum] = 0.0;
                }
                continue;
            }
            const double r = std::sqrt(rsq);
            ContactBatch& b = batches_[law];
            const int64_t c = b.count++;
            const ContactBatch::Arrays& a = arrays_[law];
            gather<Effects>(at, a, c, i, j, radsum - r, 1.0 / r, d, dt);
            const int64_t ns = b.state_size;
            if (ns > 0) {  // a law without state (bare Hertz, damping only) keeps no history
                double* h = &all_history[jj * dnum];
                a.history[c] = h;
                if (touch[jj] && h[0] == law + 1) {
                    slots_in(a.state + c, a.state_stride, h + history_header, ns);
                } else {  // new contact, or the pair's law changed (an atom changed type): start afresh
                    for (int64_t k = 0; k < ns; ++k) a.state[k * a.state_stride + c] = 0.0;
                }
                touch[jj] = 1;
                if constexpr ((Effects & EPC_EFFECT_ADHESION) != 0) a.touch[c] = &touch[jj];
            }
            if (c + 1 == block_contacts) flush(law, newton);
        }
    }
    for (std::size_t law = 0; law < batches_.size(); ++law)
        if (batches_[law].count > 0) flush(static_cast<int>(law), newton);
}

void PairEpcontact::compute(int eflag, int vflag) {
    ev_init(eflag, vflag);
    // A second evaluation of the same configuration (setup of a run, run 0, after read_restart) must not advance
    // incremental state: zero increments make every effect's update idempotent (same forces, same state).
    const bool replay = update->setupflag || static_cast<long long>(update->ntimestep) == last_step_;
    last_step_ = update->ntimestep;
    const double dt = replay ? 0.0 : update->dt;
    const bool newton = force->newton_pair != 0;

    // (A rank without atoms has no per-atom arrays: firstflag may be null there.)
    if (history_ && (history_.nlocal_neigh() != atom->nlocal || (atom->nlocal > 0 && !history_.firstflag())))
        error->one(FLERR, std::string("pair epcontact: fix NEIGH_HISTORY does not hold this list's history "
                                      "(a LAMMPS whose layout src/neigh_history_access.hpp does not match?)"));

    const std::size_t nlaws = batches_.size();
    arrays_.resize(nlaws);
    int32_t effects = 0;
    bool adhesive = false;
    for (std::size_t law = 0; law < nlaws; ++law) {
        batches_[law].clear();
        batches_[law].grow(block_contacts);
        if (energy_.size() < static_cast<std::size_t>(batches_[law].capacity())) energy_.resize(batches_[law].capacity());
        arrays_[law] = batches_[law].arrays();
        effects |= batches_[law].effects & all_effects;
        adhesive |= (batches_[law].effects & EPC_EFFECT_ADHESION) != 0;
    }
    skin_ = neighbor->skin;
    if (adhesive) return contact_loop<all_effects | EPC_EFFECT_ADHESION>(dt, newton);
    switch (effects) {
        case 0: return contact_loop<0>(dt, newton);
        case EPC_EFFECT_DAMPING: return contact_loop<EPC_EFFECT_DAMPING>(dt, newton);
        case EPC_EFFECT_TANGENTIAL: return contact_loop<EPC_EFFECT_TANGENTIAL>(dt, newton);
        case EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL:
            return contact_loop<EPC_EFFECT_DAMPING | EPC_EFFECT_TANGENTIAL>(dt, newton);
        default: return contact_loop<all_effects>(dt, newton);
    }
}

void PairEpcontact::transfer_history(double* source, double* target) {
    // The copy of a contact's history for its other atom: the same contact with the bodies swapped.
    const int law = static_cast<int>(source[0]) - 1;
    std::fill(target, target + size_history_, 0.0);
    if (law < 0 || law >= static_cast<int>(batches_.size())) return;
    target[0] = source[0];
    const std::vector<int>& signs = batches_[law].swap_signs;
    for (std::size_t k = 0; k < signs.size(); ++k) target[history_header + k] = signs[k] * source[history_header + k];
}

double PairEpcontact::single(int i, int j, int itype, int jtype, double rsq, double, double, double& fforce) {
    // The force of the contact as the last step left it, without advancing its state: its history (found in
    // i's or j's row of the list, whichever holds the pair), zero increments.
    fforce = 0.0;
    for (int k = 0; k < single_extra; ++k) svector[k] = 0.0;
    const int law = law_index_[itype][jtype];
    const double radsum = atom->radius[i] + atom->radius[j];
    const bool apart = rsq >= radsum * radsum;  // an adhesive contact may hold there (its neck)
    if (law < 0 || (apart && !(single_batches_[law].effects & EPC_EFFECT_ADHESION)) || rsq == 0.0) return 0.0;
    ContactBatch& b = single_batches_[law];
    b.clear();
    int body1 = i, body2 = j;
    const double* h = nullptr;
    if (history_ && b.state_size > 0) {
        auto find = [&](int a, int partner) -> const double* {
            if (a >= atom->nlocal) return nullptr;
            const int* jlist = list->firstneigh[a];
            for (int jj = 0; jj < list->numneigh[a]; ++jj)
                if ((jlist[jj] & NEIGHMASK) == partner)
                    return history_.firstflag()[a][jj] ? &history_.firstvalue()[a][jj * size_history_] : nullptr;
            return nullptr;
        };
        h = find(i, j);
        if (!h && (h = find(j, i))) std::swap(body1, body2);
    }
    if (apart && !(h && h[0] == law + 1)) return 0.0;  // apart and no neck
    double** x = atom->x;
    const double d[3] = {x[body2][0] - x[body1][0], x[body2][1] - x[body1][1], x[body2][2] - x[body1][2]};
    const double r = std::sqrt(rsq);
    const int64_t c = b.push();
    gather<all_effects>(AtomArrays(atom), b.arrays(), c, body1, body2, radsum - r, 1.0 / r, d, 0.0);
    for (int64_t k = 0; k < b.state_size; ++k)
        b.slot(c, k) = h && h[0] == law + 1 ? h[history_header + k] : 0.0;
    const std::string err = b.evaluate();
    if (!err.empty()) error->one(FLERR, "pair epcontact single: " + err);
    // fforce times x_i − x_j is the normal force on i.
    fforce = b.force[0] / r;
    const double swap = body1 == i ? 1.0 : -1.0;
    svector[0] = b.force[0];
    svector[1] = radsum - r;
    svector[2] = b.branch[0];
    if (b.effects & EPC_EFFECT_TANGENTIAL)
        for (int k = 0; k < 3; ++k) svector[3 + k] = swap * b.tangential_force[k];
    for (int64_t k = 0; k < b.state_size; ++k)
        svector[6 + k] = (body1 == i ? 1 : b.swap_signs[k]) * b.slot(c, k);
    double energy = 0.0;
    stored_energy(b, &energy);
    return energy;
}

double PairEpcontact::memory_usage() {
    double bytes = Pair::memory_usage();
    for (const ContactBatch& b : batches_) bytes += (b.overlap.capacity() * 24.0 + b.state.capacity()) * sizeof(double);
    return bytes;
}

}  // namespace epc_lammps
