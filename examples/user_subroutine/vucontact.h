/*
 * vucontact — the user-subroutine interface of the stand-in explicit solver (modelled on Abaqus/Explicit's
 * VUINTERACTION: the solver owns every array, hands the user routine one block of contacts at a time, and reads
 * the forces and the new state back).
 *
 * Every argument is passed by reference, so a C function and a Fortran `bind(C, name="vucontact")` subroutine
 * have the same signature. Arrays are Fortran-ordered: entry (i, k) of an (nblock × nstate) array is
 * a[i + k*nblock], i.e. each state variable is one contiguous column of the block.
 *
 *   nblock      contacts in this block (≤ the solver's block size; the last block may be shorter)
 *   nstate      state variables per contact the solver stores (the *DEPVAR of an input deck)
 *   nprops      number of interaction properties; props(nprops): E (Pa), ν, σ_y (Pa) of the sphere
 *   kinc        increment number, from 0 (only for messages)
 *   overlap     (nblock) current overlap δ, m (negative = gap)
 *   radius      (nblock) effective radius R*, m
 *   state_old   (nblock, nstate) state at the start of the increment; read only
 *   state_new   (nblock, nstate) state at the end of the increment; the routine must fill every column
 *   force       (nblock) out: repulsive normal force, N
 *   stiffness   (nblock) out: dF/dδ, N/m (an explicit solver uses it for its stable time increment)
 *   error_flag  out: 0 = fine; anything else makes the solver stop the analysis cleanly. The routine prints
 *               its own message first (the solver knows nothing about what went wrong).
 *
 * The solver may call the routine from several threads at once, on different blocks.
 */
#ifndef VUCONTACT_H
#define VUCONTACT_H

#include <stdint.h>

#define VUCONTACT_SYMBOL "vucontact"

typedef void vucontact_fn(const int32_t* nblock, const int32_t* nstate, const int32_t* nprops, const double* props,
                          const int32_t* kinc, const double* overlap, const double* radius, const double* state_old,
                          double* state_new, double* force, double* stiffness, int32_t* error_flag);

#endif /* VUCONTACT_H */
