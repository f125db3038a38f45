// Registers the epcontact styles with a running LAMMPS instance, without rebuilding LAMMPS: the style maps
// Force::pair_map and Modify::fix_map are public members of the installed headers, and LAMMPS creates every style
// through them (pair_style, fix, read_restart alike). Called by the driver right after `new LAMMPS`, or from the
// stock `lmp` through its PYTHON package (epcontact_plugin.lmp).
#include "register_styles.hpp"

#include "fix_epcontact_history.hpp"
#include "fix_epcontact_wall.hpp"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair_epcontact.hpp"

using namespace LAMMPS_NS;

namespace {
Pair* create_pair(LAMMPS* lmp) { return new epc_lammps::PairEpcontact(lmp); }
Fix* create_history(LAMMPS* lmp, int narg, char** arg) { return new epc_lammps::FixEpcontactHistory(lmp, narg, arg); }
Fix* create_wall(LAMMPS* lmp, int narg, char** arg) { return new epc_lammps::FixEpcontactWall(lmp, narg, arg); }
}  // namespace

extern "C" EPC_LAMMPS_EXPORT int epc_lammps_register(void* lammps) {
    if (!lammps) return -1;
    auto* lmp = static_cast<LAMMPS*>(lammps);
    (*lmp->force->pair_map)["epcontact"] = &create_pair;
    (*lmp->modify->fix_map)[epc_lammps::FixEpcontactHistory::style_name] = &create_history;
    (*lmp->modify->fix_map)["epcontact/wall"] = &create_wall;
    return 0;
}
