// Parses the words of an epcontact law given in a LAMMPS command (pair_coeff, fix epcontact/wall) into an
// epc_law_config. No LAMMPS types here, so the grammar is testable on its own and identical for the pair style
// and the wall:
//
//   LAW E nu [sigma_y] [material2 E2 nu2 [sigma_y2]] [yield_factor A] [parameters n p1 .. pn]
//       [damping e [limit]] [tangential mu] [rolling mu_r [epsd|constant]] [adhesion Gamma [jkr|dmt]]
//
// adhesion: the library's EPC_EFFECT_ADHESION with surface_energy = Gamma, the surface energy of EACH surface
// (J/m^2; work of adhesion w = 2 Gamma, JKR pull-off force 3 pi Gamma R*), JKR (default) or DMT.
// LAW is any name epc_law_from_name knows ("hertz", "thornton", ...). Units are those of the numbers (use
// `units si` in LAMMPS: the library works in SI). Validation of the values is the library's (epc_law_create), so
// its messages, which name the parameter and value, reach the user unchanged.
#pragma once

#include <string>
#include <vector>

#include "epcontact/epcontact.h"

namespace epc_lammps {

struct LawSpec {
    std::string law_name;
    epc_law_config config{};
    bool material2_given = false;
};

// Parses words[first..]; returns "" on success, else a message naming the offending word. `second_body` is
// EPC_BODY_SPHERE (pair) or EPC_BODY_RIGID_FLAT (wall). Without material2, a sphere pair has two equal materials.
std::string parse_law_spec(const std::vector<std::string>& words, std::size_t first, int32_t second_body,
                           LawSpec& spec);

// The law of an unset type pair I-J from the I-I and J-J specs: same law, effects and effect parameters required;
// material1 from I, material2 from J. Returns "" on success.
std::string mix_law_specs(const LawSpec& ii, const LawSpec& jj, LawSpec& ij);

// Creates the law; returns "" on success, else the library's status and message.
std::string create_law(const LawSpec& spec, epc_law** law);

}  // namespace epc_lammps
