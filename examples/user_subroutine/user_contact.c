/*
 * user_contact.c — a user subroutine (vucontact.h) that computes the normal contact force of each block with
 * epcontact's Thornton law. It has no link-time dependency on epcontact: on its first call it dlopen()s the library
 * named by the environment variable EPCONTACT_LIBRARY (e.g. /opt/epcontact/lib/libepcontact.so.1), resolves the one
 * symbol epc_get_api, checks the ABI, and from then on calls everything through the function table. So the solver
 * can load it whether or not epcontact is installed, and a missing or wrong library is an error flag with a clear
 * message, never a crash at load time.
 *
 * Thread safety: the one-time setup runs under a mutex (the first callers may race); afterwards the law is
 * immutable and shared, and each call touches only its own block's arrays, which epcontact allows concurrently.
 */
#define _POSIX_C_SOURCE 200809L

#include <dlfcn.h>
#include <pthread.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "epcontact/epcontact.h"
#include "vucontact.h"

/* The ABI this subroutine was written against. The tests build a copy with EPC_ABI_VERSION + 1 to play a
 * subroutine compiled for a newer library than the one installed. */
#ifndef USER_CONTACT_ABI
#define USER_CONTACT_ABI EPC_ABI_VERSION
#endif

#define LIBRARY_VARIABLE "EPCONTACT_LIBRARY"

#if defined(__GNUC__)
#define USER_EXPORT __attribute__((visibility("default")))
#else
#define USER_EXPORT
#endif

static pthread_mutex_t setup_mutex = PTHREAD_MUTEX_INITIALIZER;
static int setup_done; /* guarded by setup_mutex; set once, success or not */
static int setup_ok;
/* Written once under setup_mutex before setup_done is set; only read afterwards. */
static const epc_api* api;
static epc_law* law;
static int64_t law_state_size;
static double setup_props[3];

static void complain(const char* format, ...) {
    va_list args;
    va_start(args, format);
    fputs("user_contact (C): error: ", stderr);
    vfprintf(stderr, format, args);
    fputc('\n', stderr);
    va_end(args);
}

static const char* abi_status_name(int32_t status) {
    /* The table is not there when epc_get_api fails, so name its codes here. */
    switch (status) {
        case EPC_ERR_ABI_VERSION: return "EPC_ERR_ABI_VERSION";
        case EPC_ERR_NULL_POINTER: return "EPC_ERR_NULL_POINTER";
        default: return "an unexpected status";
    }
}

/* Loads the library, negotiates the ABI and creates the law. Returns 1 on success; otherwise says why, once. */
static int set_up(int32_t nprops, const double* props) {
    const char* path = getenv(LIBRARY_VARIABLE);
    if (!path || !*path) {
        complain("%s is not set: set it to the path of libepcontact.so.%d", LIBRARY_VARIABLE, USER_CONTACT_ABI);
        return 0;
    }
    /* RTLD_LOCAL: epcontact's symbols stay out of the solver's global namespace. */
    void* library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        complain("cannot load %s=%s: %s", LIBRARY_VARIABLE, path, dlerror());
        return 0;
    }
    int32_t (*get_api)(int32_t, const epc_api**) = NULL;
    void* symbol = dlsym(library, "epc_get_api");
    memcpy(&get_api, &symbol, sizeof get_api); /* POSIX guarantees the conversion; ISO C has no cast for it */
    if (!get_api) {
        complain("%s=%s has no symbol epc_get_api: it is not an epcontact library", LIBRARY_VARIABLE, path);
        dlclose(library);
        return 0;
    }
    const epc_api* table = NULL;
    const int32_t status = get_api(USER_CONTACT_ABI, &table);
    if (status != EPC_OK || !table) {
        complain("%s=%s cannot serve ABI %d (epc_get_api returned %d, %s): this subroutine needs "
                 "libepcontact.so.%d",
                 LIBRARY_VARIABLE, path, USER_CONTACT_ABI, (int)status, abi_status_name(status), USER_CONTACT_ABI);
        dlclose(library);
        return 0;
    }
    /* A table only grows: it must reach at least the last entry this subroutine calls. */
    const size_t needed = offsetof(epc_api, batch_update) + sizeof table->batch_update;
    if (table->struct_size < (int64_t)needed) {
        complain("%s=%s has a function table of %lld bytes, this subroutine needs %zu: the library is older than "
                 "the header it was compiled with",
                 LIBRARY_VARIABLE, path, (long long)table->struct_size, needed);
        dlclose(library);
        return 0;
    }
    if (nprops < 3) {
        complain("needs 3 interaction properties (E, nu, sigma_y), the solver passes nprops = %d", (int)nprops);
        return 0;
    }

    epc_law_config config;
    table->law_config_init(&config);
    config.law = EPC_LAW_THORNTON;
    config.second_body = EPC_BODY_RIGID_FLAT;
    config.material1.youngs_modulus = props[0];
    config.material1.poisson_ratio = props[1];
    config.material1.yield_stress = props[2];
    epc_law* created = NULL;
    if (table->law_create(&config, &created) != EPC_OK) {
        complain("cannot create the Thornton law from props (E = %g, nu = %g, sigma_y = %g): %s", props[0], props[1],
                 props[2], table->last_error());
        return 0;
    }
    int64_t size = 0;
    table->law_state_size(created, &size);
    api = table;
    law = created;
    law_state_size = size;
    memcpy(setup_props, props, sizeof setup_props);
    printf("user_contact (C): epcontact %s (ABI %d) from %s; Thornton law, %lld state variables per contact\n",
           table->version_string(), (int)table->abi_version, path, (long long)size);
    fflush(stdout);
    /* The law lives until the process ends, like the analysis; the library is never unloaded. */
    return 1;
}

USER_EXPORT void vucontact(const int32_t* nblock, const int32_t* nstate, const int32_t* nprops, const double* props,
                           const int32_t* kinc, const double* overlap, const double* radius, const double* state_old,
                           double* state_new, double* force, double* stiffness, int32_t* error_flag) {
    pthread_mutex_lock(&setup_mutex);
    if (!setup_done) {
        setup_ok = set_up(*nprops, props);
        setup_done = 1;
    }
    const int ok = setup_ok;
    pthread_mutex_unlock(&setup_mutex);
    if (!ok) { /* the reason was printed by the call that tried */
        *error_flag = 1;
        return;
    }
    if (*nstate < law_state_size) {
        complain("the Thornton law needs %lld state variables per contact, the solver provides nstate = %d",
                 (long long)law_state_size, (int)*nstate);
        *error_flag = 1;
        return;
    }
    if (memcmp(props, setup_props, sizeof setup_props) != 0) {
        complain("props changed after the first call: this subroutine serves one interaction property set");
        *error_flag = 1;
        return;
    }

    /* State variables beyond the law's are the user's own: carry them over unchanged. */
    memcpy(state_new, state_old, sizeof(double) * (size_t)*nblock * (size_t)*nstate);
    epc_batch batch;
    api->batch_init(&batch);
    batch.count = *nblock;
    batch.overlap = overlap;
    batch.effective_radius = radius;
    /* The solver's (nblock × nstate) Fortran-ordered array is structure-of-arrays: slot k of contact i sits at
     * state[k*nblock + i]. */
    batch.state = state_new;
    batch.state_slot_stride = *nblock;
    batch.state_contact_stride = 1;
    batch.force = force;
    batch.stiffness = stiffness;
    if (api->batch_update(law, &batch) != EPC_OK) {
        complain("increment %d: %s", (int)*kinc, api->last_error());
        *error_flag = 1;
        return;
    }
    *error_flag = 0;
}
