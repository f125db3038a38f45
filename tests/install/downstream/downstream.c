/* A downstream C program: one Hertz contact through the installed header and library. */
#include <epcontact/epcontact.h>
#include <math.h>
#include <stdio.h>

int main(void) {
    epc_law_config config;
    epc_law* law = NULL;
    epc_contact* contact = NULL;
    double force = 0.0;
    const double E = 210e9, nu = 0.3, R = 1e-3, overlap = 1e-6;
    const double expected = 4.0 / 3.0 * (E / (1 - nu * nu)) * sqrt(R) * pow(overlap, 1.5);
    epc_law_config_init(&config);
    config.material1.youngs_modulus = E;
    config.material1.poisson_ratio = nu;
    if (epc_law_create(&config, &law) != EPC_OK || epc_contact_create(law, R, 0.0, &contact) != EPC_OK ||
        epc_contact_update(contact, overlap, &force, NULL, NULL) != EPC_OK) {
        fprintf(stderr, "downstream: %s\n", epc_last_error());
        return 1;
    }
    epc_contact_destroy(&contact);
    epc_law_destroy(&law);
    printf("downstream: epcontact %s, Hertz force %.6g N (expected %.6g)\n", epc_version_string(), force, expected);
    return fabs(force - expected) <= 1e-12 * expected ? 0 : 1;
}
