// A small, deterministic run of one contact through the C ABI's handle path (epc_contact_update, one contact per
// call), for instruction profiles: callgrind counts instructions, so its figures do not depend on the machine's
// load, unlike the timed benchmarks (bench/README.md quotes them per law).
//
//   valgrind --tool=callgrind --toggle-collect=epc_contact_update build/bench/epc_profile_handle 4 20000
//   callgrind_annotate --inclusive=yes callgrind.out.* | grep epc_contact_update   # then divide by the updates
//
// Arguments: law id (EPC_LAW_*), updates. Two steel spheres (E 210 GPa, ν 0.3, σ_y 1 GPa), R* = 5 mm; one update in
// ten at −δ_y (apart), the others uniform in [0, 50 δ_y], so most unload below a maximum near 50 δ_y.
// Prints the sum of the forces (the same on every machine with the same library: a check that two builds agree).
#include <epcontact/epcontact.h>

#include <cstdio>
#include <cstdlib>
#include <random>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s LAW_ID UPDATES\n", argv[0]);
        return 2;
    }
    const int law_id = std::atoi(argv[1]), updates = std::atoi(argv[2]);
    epc_law_config c;
    epc_law_config_init_v3(&c);
    c.law = law_id;
    c.second_body = EPC_BODY_SPHERE;
    c.material1 = epc_material{210e9, 0.3, 1e9};
    c.material2 = epc_material{210e9, 0.3, 1e9};
    epc_law* law = nullptr;
    if (epc_law_create(&c, &law) != EPC_OK) {
        std::fprintf(stderr, "epc_law_create: %s\n", epc_last_error());
        return 1;
    }
    const double R = 5e-3;
    epc_law_scales scales{};
    scales.struct_size = sizeof scales;
    epc_contact* contact = nullptr;
    if (epc_law_scales_get(law, R, &scales) != EPC_OK || epc_contact_create(law, R, 0, &contact) != EPC_OK) {
        std::fprintf(stderr, "%s\n", epc_last_error());
        epc_law_destroy(&law);
        return 1;
    }
    const double dy = scales.yield_overlap;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    double sum = 0;
    for (int i = 0; i < updates; ++i) {
        const double overlap = uniform(rng) < 0.1 ? -dy : 50.0 * dy * uniform(rng);
        double force = 0, stiffness = 0, radius = 0;
        epc_contact_update(contact, overlap, &force, &stiffness, &radius);
        sum += force;
    }
    std::printf("%.17g\n", sum);
    epc_contact_destroy(&contact);
    epc_law_destroy(&law);
    return 0;
}
