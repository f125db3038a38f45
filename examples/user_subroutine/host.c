/*
 * epc_usub_host — plays the commercial explicit solver: loads a user-subroutine library (like a solver loads the
 * user's compiled routines), runs the time loop of explicit_solver.c with it, and reports. It knows nothing about
 * epcontact: the user subroutine finds the library itself, through the EPCONTACT_LIBRARY environment variable.
 *
 *   epc_usub_host --subroutine ./libuser_contact_c.so [--contacts 1000] [--block 128] [--nstate 2]
 *                 [--threads 1] [--output results.txt]
 *
 * Exit status: 0 = analysis completed; 1 = usage error or the subroutine library cannot be loaded;
 *              2 = the user subroutine raised its error flag (its message is above the solver's).
 */
#define _POSIX_C_SOURCE 200809L

#include <dlfcn.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "explicit_solver.h"
#include "vucontact.h"

static int usage(const char* program) {
    fprintf(stderr,
            "usage: %s --subroutine LIBRARY.so [--contacts N] [--block N] [--nstate N] [--threads N] "
            "[--output FILE]\n",
            program);
    return 1;
}

static int parse_count(const char* text, const char* option, int32_t minimum, int32_t* value) {
    char* end = NULL;
    const long v = strtol(text, &end, 10);
    if (!*text || *end || v < minimum || v > 100000000L) {
        fprintf(stderr, "host: --%s = '%s': must be an integer >= %d\n", option, text, (int)minimum);
        return 0;
    }
    *value = (int32_t)v;
    return 1;
}

static double seconds_now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char** argv) {
    const char* subroutine = NULL;
    const char* output = NULL;
    int32_t contacts = 1000, block = 128, nstate = 2, threads = 1;
    static const struct option options[] = {
        {"subroutine", required_argument, NULL, 's'}, {"contacts", required_argument, NULL, 'c'},
        {"block", required_argument, NULL, 'b'},      {"nstate", required_argument, NULL, 'n'},
        {"threads", required_argument, NULL, 't'},    {"output", required_argument, NULL, 'o'},
        {NULL, 0, NULL, 0}};
    int option;
    while ((option = getopt_long(argc, argv, "", options, NULL)) != -1) {
        int ok = 1;
        switch (option) {
            case 's': subroutine = optarg; break;
            case 'o': output = optarg; break;
            case 'c': ok = parse_count(optarg, "contacts", 1, &contacts); break;
            case 'b': ok = parse_count(optarg, "block", 1, &block); break;
            case 'n': ok = parse_count(optarg, "nstate", 0, &nstate); break;
            case 't': ok = parse_count(optarg, "threads", 1, &threads); break;
            default: return usage(argv[0]);
        }
        if (!ok) return 1;
    }
    if (!subroutine || optind != argc) return usage(argv[0]);

    /* RTLD_LOCAL: the subroutine's symbols stay private, as a solver loading several user libraries needs. */
    void* library = dlopen(subroutine, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "host: cannot load the user subroutine library: %s\n", dlerror());
        return 1;
    }
    vucontact_fn* routine = NULL;
    void* symbol = dlsym(library, VUCONTACT_SYMBOL);
    memcpy(&routine, &symbol, sizeof routine); /* POSIX guarantees the conversion; ISO C has no cast for it */
    if (!routine) {
        fprintf(stderr, "host: %s has no user subroutine '%s'\n", subroutine, VUCONTACT_SYMBOL);
        return 1;
    }

    solver_scene scene;
    if (solver_scene_create(&scene, contacts, block, nstate) != 0) {
        fprintf(stderr, "host: cannot build the scene (out of memory?)\n");
        return 1;
    }
    printf("host: %d contacts in blocks of %d, %d state variables, %d increments of %.3e s, %d thread(s)\n",
           (int)contacts, (int)block, (int)nstate, (int)scene.increments, scene.time_step, (int)threads);
    fflush(stdout);

    solver_results results;
    const double started = seconds_now();
    const int status = solver_run(&scene, routine, threads, &results);
    const double elapsed = seconds_now() - started;
    if (status < 0) {
        fprintf(stderr, "host: cannot run the analysis (out of memory or threads)\n");
        solver_scene_destroy(&scene);
        return 1;
    }
    if (status == 1) {
        fprintf(stderr,
                "host: the user subroutine raised error flag %d in increment %d (block starting at contact %d); "
                "analysis stopped\n",
                (int)results.error_flag, (int)results.error_increment, (int)results.error_first_contact);
        solver_results_destroy(&results);
        solver_scene_destroy(&scene);
        return 2;
    }

    /* Restitution e = rebound / impact speed, for the report (the tests check it against closed forms). */
    double e_min = 1e300, e_max = 0.0, e_sum = 0.0;
    int32_t rebounding = 0;
    for (int32_t i = 0; i < contacts; ++i) {
        const double e = -results.velocity[i] / scene.impact_velocity[i];
        if (e > 0.0) ++rebounding;
        e_sum += e;
        if (e < e_min) e_min = e;
        if (e > e_max) e_max = e;
    }
    printf("host: %d of %d spheres rebounded; restitution min %.4f mean %.4f max %.4f; %.3f s wall, "
           "%.1f ns per contact update\n",
           (int)rebounding, (int)contacts, e_min, e_sum / contacts, e_max, elapsed,
           1e9 * elapsed / ((double)contacts * scene.increments));
    int exit_status = 0;
    if (output) {
        FILE* out = fopen(output, "w");
        if (!out) {
            fprintf(stderr, "host: cannot write %s\n", output);
            exit_status = 1;
        } else {
            solver_write(&scene, &results, out);
            if (fclose(out) != 0) exit_status = 1;
        }
    }
    solver_results_destroy(&results);
    solver_scene_destroy(&scene);
    /* The library stays loaded until exit: the subroutine's law lives as long as the analysis. */
    return exit_status;
}
