// The laws under stress, read from the library's own catalogue (epc_law_count / epc_law_info_get), so a law that
// joins the registry joins every stress test without an edit here. Only the public C header is used.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "epcontact/epcontact.h"

namespace stress {

struct LawCase {
    int32_t id = 0;
    std::string name;
    int64_t state_size = 0;
    bool closed_form = true;
};

// How GoogleTest prints a parameter ("thornton (id 2)").
void PrintTo(const LawCase& c, std::ostream* os);

// Every law the loaded library ships, in catalogue order.
std::vector<LawCase> all_laws();
// For INSTANTIATE_TEST_SUITE_P names: "thornton".
std::string law_case_name(const LawCase& c);

struct Body {
    double E, nu, sigma_y; // Pa, -, Pa
    double radius;         // m
};

// A contact pair: sphere 1 against a rigid flat or against sphere 2.
struct PairCase {
    std::string name;
    Body body1;
    bool flat;
    Body body2; // ignored for a flat
    double effective_radius() const;
};

// Steel (E 210 GPa, ν 0.3, σ_y 1 GPa, R 5 mm) on a rigid flat: the default pair.
PairCase steel_on_flat();
// Identical steel spheres, and a hard small sphere against a soft large one (E ratio 1000, radius ratio 1000)
// and the reverse.
std::vector<PairCase> representative_pairs();
// E/σ_y from 10 to 1e5 and ν from 0 to 0.499, on a flat, identical spheres, and very dissimilar spheres.
std::vector<PairCase> material_grid();

// The config for law c and pair p. Law-specific parameters: parameter_count = 0 takes the law's defaults (the
// header's promise); a law that cannot run on its defaults gets its values in law_parameters() in the .cpp.
epc_law_config make_config(const LawCase& c, const PairCase& p);

struct LawDeleter {
    void operator()(epc_law* law) const { epc_law_destroy(&law); }
};
struct ContactDeleter {
    void operator()(epc_contact* contact) const { epc_contact_destroy(&contact); }
};
using LawPtr = std::unique_ptr<epc_law, LawDeleter>;
using ContactPtr = std::unique_ptr<epc_contact, ContactDeleter>;

// Creates the law or fails the current test (ADD_FAILURE) with the library's message; returns nullptr then.
LawPtr create_law(const LawCase& c, const PairCase& p);
ContactPtr create_contact(const epc_law* law, double effective_radius, double effective_mass = 0.0);
epc_law_scales scales_of(const epc_law* law, double effective_radius);

// A length the law's behaviour is organised around: δ_y for a law that yields, else 1e-4 R* (Hertz-like laws
// have no intrinsic length; any small fraction of R* exercises them the same way).
double reference_overlap(const epc_law_scales& s, double effective_radius);

std::vector<double> get_state(const epc_contact* contact, int64_t size);
int32_t branch_of(const epc_contact* contact);

}  // namespace stress
