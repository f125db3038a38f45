/*
 * explicit_solver — the time loop of the stand-in commercial solver: `contacts` steel spheres, each hitting a rigid
 * wall at its own speed, integrated with an explicit (leapfrog) scheme. The contact force comes from a user routine
 * (vucontact.h) called block by block. The solver owns all arrays, including the state stateOld/stateNew of each
 * block as Fortran-ordered (nblock × nstate) arrays, and swaps the two after every increment.
 *
 * The host program (host.c) runs it with a dlopen'ed user subroutine; tests/abi/linked_reference.c runs the very
 * same scene with a routine that calls epcontact directly, to prove both paths agree bit for bit.
 */
#ifndef EXPLICIT_SOLVER_H
#define EXPLICIT_SOLVER_H

#include <stdint.h>
#include <stdio.h>

#include "vucontact.h"

#define SOLVER_NPROPS 3

typedef struct solver_scene {
    int32_t contacts;   /* sphere–wall contacts */
    int32_t block_size; /* contacts per call of the user routine (128, as explicit solvers use) */
    int32_t nstate;     /* state variables per contact the solver stores */
    double props[SOLVER_NPROPS]; /* interaction properties: E (Pa), ν, σ_y (Pa) of the spheres; the wall is rigid */
    double density;     /* kg/m³ */
    double* radius;     /* m, per contact */
    double* mass;       /* kg */
    double* impact_velocity; /* m/s, towards the wall */
    double time_step;   /* s: a fixed fraction of the shortest Hertz contact time */
    int32_t increments; /* enough for the slowest contact to end */
} solver_scene;

typedef struct solver_results {
    double* velocity;    /* approach velocity at the end, m/s (negative: rebounding) */
    double* max_overlap; /* the largest overlap reached, m */
    double* max_force;   /* the largest force returned, N */
    double* state;       /* the final state, Fortran-ordered per block exactly as the solver stores it */
    int32_t error_flag;  /* the first non-zero error flag of the user routine, else 0 */
    int32_t error_increment;
    int32_t error_first_contact; /* first contact of the block that failed */
} solver_results;

/* Builds the scene (radii 1–2 mm, impact speeds 0.02–2 m/s, steel with σ_y = 1 GPa). Returns 0, or -1 if out of
 * memory or the sizes are not positive. */
int solver_scene_create(solver_scene* scene, int32_t contacts, int32_t block_size, int32_t nstate);
void solver_scene_destroy(solver_scene* scene);

/* Runs the time loop with `threads` threads, each taking every threads-th block. Returns 0 when the analysis
 * completed, 1 when the user routine raised its error flag (see results), -1 if out of resources. */
int solver_run(const solver_scene* scene, vucontact_fn* user_routine, int32_t threads, solver_results* results);
void solver_results_destroy(solver_results* results);

/* One line per contact, every double in C99 hexadecimal notation (%a) so that two files are equal exactly when
 * the results are equal bit for bit. */
void solver_write(const solver_scene* scene, const solver_results* results, FILE* out);

#endif /* EXPLICIT_SOLVER_H */
