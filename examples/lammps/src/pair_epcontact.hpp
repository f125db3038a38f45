// pair_style epcontact: any epcontact law (and its effects) between granular spheres, one law per type pair,
// evaluated in batches through the library's C ABI: the contacts of each law are gathered from the neighbour list
// into caller-owned arrays (SoA state), block_contacts at a time, and each full block is updated with one
// epc_batch_update and scattered while its arrays are still in cache.
//
//   pair_style epcontact [R_max] [impact_velocity V]
//                                           R_max: largest radius ever present (default: the largest at init)
//                                           V: largest impact velocity expected, for the timestep check (default:
//                                           twice the largest atom speed at the start of each run)
//   pair_coeff I J LAW E nu [sigma_y] [material2 ...] [damping e] [tangential mu] [rolling mu_r [epsd|constant]]
//              [adhesion Gamma [jkr|dmt]]     Gamma: surface energy of each surface, J/m^2 (law_spec.hpp)
//   pair_coeff * * scene FILE.json NAME_1 .. NAME_ntypes   (material names per type; NULL: no interaction)
//
// At each run's start the timestep is checked against epc_law_time_step for the smallest radius and density of each
// type pair: a warning if it is above the suggested step (min(0.2 Rayleigh time, contact time / 50)).
// Needs atom_style sphere, comm_modify vel yes; newton on or off. Unset I-J pairs are mixed from I-I and J-J when
// both use the same law and effects (material1 from I, material2 from J).
//
// History: LAMMPS's own per-neighbour mechanism (fix NEIGH_HISTORY, as pair granular; it carries the history
// through reneighbouring, migration between ranks, newton on's reverse communication and restart files). Each
// neighbour of a size list with history holds size_history() doubles: [law index + 1 (0: fresh), law state].
// The tag makes transfer_history (the copy for the other atom of the contact: each state slot times its
// epc_law_state_slot_swap_sign) law-aware, and a pair whose law changed (an atom changed type) starts afresh.
// The fix is made at init with an ID that names the laws' layout (law ids, effects, state sizes), so that a
// restart file written under other pair coefficients is not read as this one's history (LAMMPS reports its
// data as unused). No law with state: no history at all.
// Adhesion: an adhesive contact pulls at negative overlap (the JKR neck) and keeps its history there until the library
// lets it go (state slot adhesion_attached = 0); the cut-off of each type pair adds the elastic neck's length, and
// the neighbour skin must be at least that long (init_style stops otherwise; see adhesion_reach in the .cpp).
//
// single() (compute pair/local): energy as below, fforce from the normal force; extra values p1 normal force F_n (N),
// p2 overlap (m), p3 branch (EPC_BRANCH_*), p4..p6 tangential force on atom i (N), p7.. the law's state slots
// as seen from atom i (their names: epc_law_state_slot_name, printed to the log at init per type pair).
// Energy (on the steps LAMMPS asks for it): the elastic energy stored in each contact, the work its normal force
// returns on unloading from the present state (stored_energy, pair_epcontact.cpp); the virial is tallied per
// contact (ev_tally_xyz: the force on i and x_i − x_j; torques do not enter it).
//
// Geometry of a contact (i, j) — the library's convention, body 1 = i:
//   n = (x_j − x_i)/|x_j − x_i| (from i to j), δ = r_i + r_j − |x_j − x_i|, R* = r_i r_j/(r_i + r_j),
//   m* = m_i m_j/(m_i + m_j), dδ/dt = (v_i − v_j)·n,
//   contact point velocity of each body: c_i = v_i + ω_i × (ℓ_i n), c_j = v_j + ω_j × (−ℓ_j n),
//   with the lever arms ℓ_i = r_i − δ/2, ℓ_j = r_j − δ/2 (the contact plane halves the overlap),
//   tangential increment Δξ = (c_i − c_j) Δt, rolling rotation increment Δθ = (ω_i − ω_j) Δt.
// Forces and torques from the library's normal force F_n, tangential force F_t on i and rolling torque M_r on i:
//   f_i = −F_n n + F_t,                  f_j = −f_i,
//   τ_i = ℓ_i n × F_t + M_r,             τ_j = (−ℓ_j n) × (−F_t) − M_r = ℓ_j n × F_t − M_r.
// (With LAMMPS's own n_L = (x_i − x_j)/r = −n this reads τ_i = −ℓ_i n_L × F_t, as in pair granular.)
// Every quantity is a difference of per-body terms computed by the same code, so evaluating the contact as (j, i)
// gives exactly the negated vectors: the two ranks that share a contact compute bit-identical swapped states.
#pragma once

#include <string>
#include <vector>

#include "contact_batch.hpp"
#include "epcontact/epcontact.h"
#include "law_spec.hpp"
#include "neigh_history_access.hpp"
#include "pair.h"

namespace epc_lammps {

class PairEpcontact : public LAMMPS_NS::Pair {
public:
    explicit PairEpcontact(LAMMPS_NS::LAMMPS* lmp);
    ~PairEpcontact() override;

    void compute(int eflag, int vflag) override;
    void settings(int narg, char** arg) override;
    void coeff(int narg, char** arg) override;
    void init_style() override;
    double init_one(int i, int j) override;
    double memory_usage() override;
    double single(int i, int j, int itype, int jtype, double rsq, double factor_coul, double factor_lj,
                  double& fforce) override;
    void transfer_history(double* source, double* target) override;

    // For diagnostics (fix EPCONTACT/HISTORY): the laws, the history layout, the list it lives on.
    const std::vector<ContactBatch>& batches() const { return batches_; }
    const NeighHistoryView& history() const { return history_; }
    int size_history() const { return size_history_; }
    LAMMPS_NS::NeighList* neighbour_list() const { return list; }
    static constexpr int history_header = 1;  // the law tag before the state slots

private:
    void allocate();
    int add_law(const epc_law* law, bool owned);
    void ensure_diagnostics();
    void ensure_history(int size_history);
    void check_time_step();
    void adhesion_reach();
    void neck_beyond_skin(int i, int j, double overlap);
    // The contact loop (contacts in blocks per law, pair_epcontact.cpp) for the union of the laws' effects.
    template <int32_t Effects>
    void contact_loop(double dt, bool newton);
    void flush(int law, bool newton);
    template <int32_t Effects>
    void scatter_block(int law, bool newton);
    // Contacts per batch call: the block's arrays (~200 bytes per contact) stay in the L2 cache between the
    // gather, the library's update and the scatter.
    static constexpr int64_t block_contacts = 256;
    void stored_energy(ContactBatch& b, double* energy);
    ContactBatch probe_;                     // stored_energy's evaluations
    std::vector<double> low_, work_, energy_;

    double radius_max_setting_ = 0.0;
    double impact_velocity_setting_ = 0.0;  // m/s, 0: twice the largest atom speed at init
    std::vector<double> type_radius_max_;        // per type, set at init
    std::vector<std::vector<double>> reach_;     // [I][J] adhesive neck below zero overlap (m), 0 without adhesion
    double skin_ = 0.0;                          // neighbor skin, during compute()
    std::vector<std::vector<int>> law_index_;    // [I][J] -> index into laws_ / batches_, -1: no interaction
    std::vector<std::vector<LawSpec>> specs_;    // [I][J] from pair_coeff (coefficient mode)
    std::vector<std::vector<int>> spec_set_;
    std::vector<const epc_law*> laws_;
    std::vector<epc_law*> owned_laws_;
    std::vector<ContactBatch> batches_;
    std::vector<ContactBatch::Arrays> arrays_;  // batches_[k].arrays(), during compute()
    epc_scene* scene_ = nullptr;
    bool scene_mode_ = false;
    bool laws_current_ = false;  // laws_ match the coefficients
    NeighHistoryView history_;    // the NEIGH_HISTORY fix, if a law has state
    int size_history_ = 0;
    int history_newton_ = 0;      // newton_pair when the history fix was made
    std::vector<ContactBatch> single_batches_;  // per law, one contact for single()
    long long last_step_ = -1;
};

}  // namespace epc_lammps
