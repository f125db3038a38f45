/*
 * The Fortran mirrors of the C structs that the Fortran user subroutine (examples/user_subroutine/epcontact_dl.f90)
 * passes to epcontact must have the C compiler's size and offsets: the library checks struct_size, but a field in
 * the wrong place would be read silently. Compares every component the mirror declares with offsetof.
 */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "epcontact/epcontact.h"

int fortran_mirror_layout(int which, int64_t* layout, int capacity); /* tests/abi/fortran_mirror_layout.f90 */

static int failures = 0;

static void compare(int which, const char* name, const char* const* fields, const int64_t* expected, int count,
                    int prefix_only) {
    int64_t layout[64];
    const int n = fortran_mirror_layout(which, layout, 64);
    if (n != count) {
        printf("FAIL %s: the Fortran mirror reports %d entries, the test expects %d\n", name, n, count);
        ++failures;
        return;
    }
    /* entry 0 is the size: equal for structs the caller owns, a prefix for the library-owned table */
    if (prefix_only ? layout[0] > expected[0] : layout[0] != expected[0]) {
        printf("FAIL %s: Fortran size %lld, C size %lld\n", name, (long long)layout[0], (long long)expected[0]);
        ++failures;
    }
    for (int k = 1; k < n; ++k)
        if (layout[k] != expected[k]) {
            printf("FAIL %s.%s: Fortran offset %lld, C offset %lld\n", name, fields[k], (long long)layout[k],
                   (long long)expected[k]);
            ++failures;
        }
}

#define OFF(type, field) (int64_t) offsetof(type, field)

int main(void) {
    {
        const char* f[] = {"size", "youngs_modulus", "poisson_ratio", "yield_stress"};
        const int64_t e[] = {sizeof(epc_material), OFF(epc_material, youngs_modulus),
                             OFF(epc_material, poisson_ratio), OFF(epc_material, yield_stress)};
        compare(1, "epc_material", f, e, 4, 0);
    }
    {
        const char* f[] = {"size", "struct_size", "law", "second_body", "material1", "material2",
                           "yield_pressure_factor", "parameter_count", "effects", "parameters", "restitution",
                           "friction_coefficient", "rolling_friction", "rolling_model", "limit_damping"};
        const int64_t e[] = {sizeof(epc_law_config), OFF(epc_law_config, struct_size), OFF(epc_law_config, law),
                             OFF(epc_law_config, second_body), OFF(epc_law_config, material1),
                             OFF(epc_law_config, material2), OFF(epc_law_config, yield_pressure_factor),
                             OFF(epc_law_config, parameter_count), OFF(epc_law_config, effects),
                             OFF(epc_law_config, parameters), OFF(epc_law_config, restitution),
                             OFF(epc_law_config, friction_coefficient), OFF(epc_law_config, rolling_friction),
                             OFF(epc_law_config, rolling_model), OFF(epc_law_config, limit_damping)};
        compare(2, "epc_law_config", f, e, 15, 0);
    }
    {
        const char* f[] = {"size", "struct_size", "count", "overlap", "overlap_stride", "effective_radius",
                           "effective_radius_stride", "effective_mass", "effective_mass_stride", "state",
                           "state_slot_stride", "state_contact_stride", "force", "force_stride", "stiffness",
                           "stiffness_stride", "contact_radius", "contact_radius_stride", "branch", "branch_stride",
                           "overlap_rate", "overlap_rate_stride", "normal", "normal_stride", "tangential_increment",
                           "tangential_increment_stride", "rotation_increment", "rotation_increment_stride",
                           "tangential_force", "tangential_force_stride", "rolling_torque", "rolling_torque_stride"};
        const int64_t e[] = {
            sizeof(epc_batch), OFF(epc_batch, struct_size), OFF(epc_batch, count), OFF(epc_batch, overlap),
            OFF(epc_batch, overlap_stride), OFF(epc_batch, effective_radius), OFF(epc_batch, effective_radius_stride),
            OFF(epc_batch, effective_mass), OFF(epc_batch, effective_mass_stride), OFF(epc_batch, state),
            OFF(epc_batch, state_slot_stride), OFF(epc_batch, state_contact_stride), OFF(epc_batch, force),
            OFF(epc_batch, force_stride), OFF(epc_batch, stiffness), OFF(epc_batch, stiffness_stride),
            OFF(epc_batch, contact_radius), OFF(epc_batch, contact_radius_stride), OFF(epc_batch, branch),
            OFF(epc_batch, branch_stride), OFF(epc_batch, overlap_rate), OFF(epc_batch, overlap_rate_stride),
            OFF(epc_batch, normal), OFF(epc_batch, normal_stride), OFF(epc_batch, tangential_increment),
            OFF(epc_batch, tangential_increment_stride), OFF(epc_batch, rotation_increment),
            OFF(epc_batch, rotation_increment_stride), OFF(epc_batch, tangential_force),
            OFF(epc_batch, tangential_force_stride), OFF(epc_batch, rolling_torque),
            OFF(epc_batch, rolling_torque_stride)};
        compare(3, "epc_batch", f, e, 32, 0);
    }
    {
        const char* f[] = {"size", "struct_size", "abi_version", "version", "version_string", "last_error",
                           "law_config_init", "law_create", "law_state_size", "batch_init", "batch_update",
                           "normal_impact"};
        const int64_t e[] = {sizeof(epc_api), OFF(epc_api, struct_size), OFF(epc_api, abi_version),
                             OFF(epc_api, version), OFF(epc_api, version_string), OFF(epc_api, last_error),
                             OFF(epc_api, law_config_init), OFF(epc_api, law_create), OFF(epc_api, law_state_size),
                             OFF(epc_api, batch_init), OFF(epc_api, batch_update), OFF(epc_api, normal_impact)};
        compare(4, "epc_api", f, e, 12, 1);
    }
    /* The Fortran table mirror ends with normal_impact, the last entry of 0.1.0. */
    {
        int64_t layout[64];
        fortran_mirror_layout(4, layout, 64);
        if (layout[0] != OFF(epc_api, normal_impact) + (int64_t)sizeof(void (*)(void))) {
            printf("FAIL epc_api: the Fortran mirror is %lld bytes, 0.1.0's entries end at %lld\n",
                   (long long)layout[0], (long long)(OFF(epc_api, normal_impact) + 8));
            ++failures;
        }
    }
    if (!failures) printf("fortran_mirror_layout: the Fortran mirrors match the C header\n");
    return failures ? 1 : 0;
}
