/*
 * The C twin of die_compaction.f90: the same die-compaction scene, the same algorithm and the same order of every
 * floating-point operation, calling the C ABI (epc_batch_update) directly. Its punch curve must equal the Fortran
 * one to the last bit; tests/fortran compares the two CSV files.
 *
 *   die_compaction_c [output.csv [law]]        defaults: punch_curve_c.csv, thornton
 *
 * Arrays keep the Fortran layout: particle i of the Fortran code is index i-1 here; a Fortran array a(ld, nslot)
 * is a[slot*ld + i]. Constants are those of dem_parameters.f90 (keep the two files in step).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "epcontact/epcontact.h"

/* ---- dem_parameters.f90 ---- */
static const double pi = 3.14159265358979323846;
#define MAX_PARTICLES 400
#define MAX_PAIRS 8000
#define NWALL 6
#define MAX_SLOTS 8
#define SITES_PER_ROW 6
#define LAYERS 10
static const double radius_max = 1.0e-3, radius_min = 0.8e-3;
#define DIE_WIDTH (2 * SITES_PER_ROW * radius_max)
static const double youngs_modulus = 8.0e9, poisson_ratio = 0.3, yield_stress = 60.0e6, density = 1500.0;
static const double time_step = 1.0e-7;
static const double punch_speed = 0.5;
#define STEPS_DOWN 70000
#define STEPS_UP 6000
static const double damping_rate = 1.0e4;
#define SKIN (0.1 * radius_max)
#define OUTPUT_EVERY 50

/* Stops with the library's message, as the Fortran module does when no stat argument is given. */
static void check(int32_t status, const char* where) {
    if (status == EPC_OK) return;
    fprintf(stderr, "die_compaction_c: %s: %s -- %s\n", where, epc_status_string(status), epc_last_error());
    exit(1);
}

/* ---- dem_packing.f90 ---- */
static int build_packing(double* x, double* y, double* z, double* radius, double* mass) {
    int n = 0;
    for (int layer = 0; layer <= LAYERS - 1; ++layer) {
        int sites;
        double offset;
        if (layer % 2 == 0) {
            sites = SITES_PER_ROW;
            offset = radius_max;
        } else {
            sites = SITES_PER_ROW - 1;
            offset = 2 * radius_max;
        }
        for (int row = 0; row <= sites - 1; ++row) {
            for (int column = 0; column <= sites - 1; ++column) {
                n = n + 1; /* the Fortran particle number */
                const int i = n - 1;
                x[i] = offset + 2 * radius_max * (double)column;
                y[i] = offset + 2 * radius_max * (double)row;
                const int spread = (37 * n + 11) % 97;
                radius[i] = radius_min + (radius_max - radius_min) * ((double)spread / 96.0);
                mass[i] = density * (4.0 / 3.0) * pi * (radius[i] * radius[i] * radius[i]);
                z[i] = radius[i];
                for (int j = 0; j < i; ++j) {
                    const double horizontal = (x[i] - x[j]) * (x[i] - x[j]) + (y[i] - y[j]) * (y[i] - y[j]);
                    const double reach = (radius[i] + radius[j]) * (radius[i] + radius[j]);
                    if (horizontal < reach) {
                        const double resting = z[j] + sqrt(reach - horizontal);
                        if (resting > z[i]) z[i] = resting;
                    }
                }
            }
        }
    }
    return n;
}

/* ---- dem_contacts.f90 ---- */
static int old_i[MAX_PAIRS], old_j[MAX_PAIRS];
static double old_state[MAX_SLOTS * MAX_PAIRS];

/* pair_i/pair_j hold Fortran particle numbers (1-based) so that the (i, j) ordering is literally the same. */
static int build_pair_list(int n, const double* x, const double* y, const double* z, const double* radius, int npair,
                           int* pair_i, int* pair_j, double* pair_radius, double* pair_state, int nslot) {
    const int old_npair = npair;
    for (int k = 0; k < npair; ++k) {
        old_i[k] = pair_i[k];
        old_j[k] = pair_j[k];
        for (int slot = 0; slot < nslot; ++slot) old_state[slot * MAX_PAIRS + k] = pair_state[slot * MAX_PAIRS + k];
    }
    npair = 0;
    int old = 1;
    for (int i = 1; i <= n - 1; ++i) {
        for (int j = i + 1; j <= n; ++j) {
            const double dx = x[j - 1] - x[i - 1];
            const double dy = y[j - 1] - y[i - 1];
            const double dz = z[j - 1] - z[i - 1];
            const double cutoff = radius[i - 1] + radius[j - 1] + SKIN;
            if (dx * dx + dy * dy + dz * dz < cutoff * cutoff) {
                npair = npair + 1;
                if (npair > MAX_PAIRS) {
                    fprintf(stderr, "build_pair_list: more pairs than max_pairs\n");
                    exit(1);
                }
                const int p = npair - 1;
                pair_i[p] = i;
                pair_j[p] = j;
                pair_radius[p] = radius[i - 1] * radius[j - 1] / (radius[i - 1] + radius[j - 1]);
                for (int slot = 0; slot < nslot; ++slot) pair_state[slot * MAX_PAIRS + p] = 0;
                while (old <= old_npair) {
                    if (old_i[old - 1] > i || (old_i[old - 1] == i && old_j[old - 1] >= j)) break;
                    old = old + 1;
                }
                if (old <= old_npair && old_i[old - 1] == i && old_j[old - 1] == j)
                    for (int slot = 0; slot < nslot; ++slot)
                        pair_state[slot * MAX_PAIRS + p] = old_state[slot * MAX_PAIRS + old - 1];
            }
        }
    }
    return npair;
}

/* One batched call over host arrays with SoA state of leading dimension `ld`. */
static void batch(const epc_law* law, int64_t count, const double* overlap, const double* effective_radius,
                  double* state, int64_t ld, double* force, const char* where) {
    epc_batch b;
    check(epc_batch_init(&b), where);
    b.count = count;
    b.state_slot_stride = ld;
    b.state_contact_stride = 1;
    if (count > 0) {
        b.overlap = overlap;
        b.effective_radius = effective_radius;
        b.state = state;
        b.force = force;
    }
    check(epc_batch_update(law, &b), where);
}

static void pair_forces(const epc_law* law, int n, const double* x, const double* y, const double* z,
                        const double* radius, int npair, const int* pair_i, const int* pair_j,
                        const double* pair_radius, double* pair_state, double* pair_overlap, double* pair_distance,
                        double* pair_force, double* fx, double* fy, double* fz) {
    if (n < 2) return;
    for (int k = 0; k < npair; ++k) {
        const int i = pair_i[k] - 1, j = pair_j[k] - 1;
        const double dx = x[j] - x[i];
        const double dy = y[j] - y[i];
        const double dz = z[j] - z[i];
        pair_distance[k] = sqrt(dx * dx + dy * dy + dz * dz);
        pair_overlap[k] = radius[i] + radius[j] - pair_distance[k];
    }
    batch(law, npair, pair_overlap, pair_radius, pair_state, MAX_PAIRS, pair_force, "pair_forces");
    for (int k = 0; k < npair; ++k) {
        if (pair_force[k] > 0) {
            const int i = pair_i[k] - 1, j = pair_j[k] - 1;
            const double f = pair_force[k] / pair_distance[k];
            const double dx = x[j] - x[i];
            const double dy = y[j] - y[i];
            const double dz = z[j] - z[i];
            fx[i] = fx[i] - f * dx;
            fy[i] = fy[i] - f * dy;
            fz[i] = fz[i] - f * dz;
            fx[j] = fx[j] + f * dx;
            fy[j] = fy[j] + f * dy;
            fz[j] = fz[j] + f * dz;
        }
    }
}

static void wall_forces(const epc_law* law, int n, const double* x, const double* y, const double* z,
                        const double* radius, double z_punch, double* wall_radius, double* wall_state,
                        double* wall_overlap, double* wall_force, double* fx, double* fy, double* fz,
                        double* punch_force, double* bottom_force) {
    for (int i = 0; i < n; ++i) {
        wall_overlap[i] = radius[i] - x[i];
        wall_overlap[n + i] = radius[i] - (DIE_WIDTH - x[i]);
        wall_overlap[2 * n + i] = radius[i] - y[i];
        wall_overlap[3 * n + i] = radius[i] - (DIE_WIDTH - y[i]);
        wall_overlap[4 * n + i] = radius[i] - z[i];
        wall_overlap[5 * n + i] = radius[i] - (z_punch - z[i]);
        for (int w = 0; w < NWALL; ++w) wall_radius[w * n + i] = radius[i];
    }
    batch(law, (int64_t)NWALL * n, wall_overlap, wall_radius, wall_state, NWALL * MAX_PARTICLES, wall_force,
          "wall_forces");
    *punch_force = 0;
    *bottom_force = 0;
    for (int i = 0; i < n; ++i) {
        fx[i] = fx[i] + wall_force[i];
        fx[i] = fx[i] - wall_force[n + i];
        fy[i] = fy[i] + wall_force[2 * n + i];
        fy[i] = fy[i] - wall_force[3 * n + i];
        fz[i] = fz[i] + wall_force[4 * n + i];
        fz[i] = fz[i] - wall_force[5 * n + i];
        *bottom_force = *bottom_force + wall_force[4 * n + i];
        *punch_force = *punch_force + wall_force[5 * n + i];
    }
}

static double largest_relative_overlap(int count, const double* overlap, const double* effective_radius) {
    double largest = 0;
    for (int k = 0; k < count; ++k)
        if (overlap[k] / effective_radius[k] > largest) largest = overlap[k] / effective_radius[k];
    return largest;
}

/* ---- dem_integrate.f90 ---- */
static void advance(int n, const double* mass, const double* fx, const double* fy, const double* fz, double* vx,
                    double* vy, double* vz, double* x, double* y, double* z) {
    for (int i = 0; i < n; ++i) {
        vx[i] = vx[i] + time_step * (fx[i] / mass[i] - damping_rate * vx[i]);
        vy[i] = vy[i] + time_step * (fy[i] / mass[i] - damping_rate * vy[i]);
        vz[i] = vz[i] + time_step * (fz[i] / mass[i] - damping_rate * vz[i]);
        x[i] = x[i] + time_step * vx[i];
        y[i] = y[i] + time_step * vy[i];
        z[i] = z[i] + time_step * vz[i];
    }
}

static double max_displacement_squared(int n, const double* x, const double* y, const double* z, const double* x_ref,
                                       const double* y_ref, const double* z_ref) {
    double largest = 0;
    for (int i = 0; i < n; ++i) {
        const double d2 = (x[i] - x_ref[i]) * (x[i] - x_ref[i]) + (y[i] - y_ref[i]) * (y[i] - y_ref[i]) +
                          (z[i] - z_ref[i]) * (z[i] - z_ref[i]);
        if (d2 > largest) largest = d2;
    }
    return largest;
}

static double kinetic_energy(int n, const double* mass, const double* vx, const double* vy, const double* vz) {
    double energy = 0;
    for (int i = 0; i < n; ++i) energy = energy + 0.5 * mass[i] * (vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
    return energy;
}

/* ---- die_compaction.f90 ---- */
static double x[MAX_PARTICLES], y[MAX_PARTICLES], z[MAX_PARTICLES], radius[MAX_PARTICLES], mass[MAX_PARTICLES];
static double vx[MAX_PARTICLES], vy[MAX_PARTICLES], vz[MAX_PARTICLES];
static double fx[MAX_PARTICLES], fy[MAX_PARTICLES], fz[MAX_PARTICLES];
static double x_ref[MAX_PARTICLES], y_ref[MAX_PARTICLES], z_ref[MAX_PARTICLES];
static int pair_i[MAX_PAIRS], pair_j[MAX_PAIRS];
static double pair_radius[MAX_PAIRS], pair_state[MAX_SLOTS * MAX_PAIRS];
static double pair_overlap[MAX_PAIRS], pair_distance[MAX_PAIRS], pair_force[MAX_PAIRS];
static double wall_radius[NWALL * MAX_PARTICLES], wall_state[MAX_SLOTS * NWALL * MAX_PARTICLES];
static double wall_overlap[NWALL * MAX_PARTICLES], wall_force[NWALL * MAX_PARTICLES];

static epc_law* create_law(const char* name, int32_t second_body) {
    epc_law_config config;
    int32_t id = 0;
    check(epc_law_config_init(&config), "epc_law_config_init");
    check(epc_law_from_name(name, &id), "epc_law_from_name");
    config.law = id;
    config.second_body = second_body;
    config.material1 = (epc_material){youngs_modulus, poisson_ratio, yield_stress};
    config.material2 = config.material1;
    epc_law* law = NULL;
    check(epc_law_create(&config, &law), "epc_law_create");
    return law;
}

int main(int argc, char** argv) {
    const char* output_path = argc >= 2 ? argv[1] : "punch_curve_c.csv";
    const char* law_name = argc >= 3 ? argv[2] : "thornton";

    epc_law* pair_law = create_law(law_name, EPC_BODY_SPHERE);
    epc_law* wall_law = create_law(law_name, EPC_BODY_RIGID_FLAT);
    int64_t nslot64 = 0;
    check(epc_law_state_size(pair_law, &nslot64), "epc_law_state_size");
    const int nslot = (int)nslot64;
    if (nslot > MAX_SLOTS) {
        fprintf(stderr, "die_compaction_c: the law keeps more state than max_slots\n");
        return 1;
    }

    const int n = build_packing(x, y, z, radius, mass);
    int npair = build_pair_list(n, x, y, z, radius, 0, pair_i, pair_j, pair_radius, pair_state, nslot);
    memcpy(x_ref, x, sizeof x);
    memcpy(y_ref, y, sizeof y);
    memcpy(z_ref, z, sizeof z);
    int rebuilds = 1;

    double z_start = 0;
    for (int i = 0; i < n; ++i)
        if (z[i] + radius[i] > z_start) z_start = z[i] + radius[i];
    const double z_bottom = z_start - punch_speed * time_step * (double)STEPS_DOWN;

    FILE* out = fopen(output_path, "w");
    if (!out) {
        fprintf(stderr, "die_compaction_c: cannot write %s\n", output_path);
        return 1;
    }
    fprintf(out, "step,time_s,punch_displacement_m,punch_force_N,bottom_force_N,kinetic_energy_J\n");
    double max_punch_force = 0, z_punch = z_start, punch_force = 0, bottom_force = 0;
    double max_pair_overlap = 0, max_wall_overlap = 0;
    for (int step = 0; step <= STEPS_DOWN + STEPS_UP; ++step) {
        if (step <= STEPS_DOWN)
            z_punch = z_start - punch_speed * time_step * (double)step;
        else
            z_punch = z_bottom + punch_speed * time_step * (double)(step - STEPS_DOWN);
        if (max_displacement_squared(n, x, y, z, x_ref, y_ref, z_ref) > 0.25 * SKIN * SKIN) {
            npair = build_pair_list(n, x, y, z, radius, npair, pair_i, pair_j, pair_radius, pair_state, nslot);
            memcpy(x_ref, x, sizeof x);
            memcpy(y_ref, y, sizeof y);
            memcpy(z_ref, z, sizeof z);
            rebuilds = rebuilds + 1;
        }
        for (int i = 0; i < n; ++i) fx[i] = fy[i] = fz[i] = 0;
        pair_forces(pair_law, n, x, y, z, radius, npair, pair_i, pair_j, pair_radius, pair_state, pair_overlap,
                    pair_distance, pair_force, fx, fy, fz);
        wall_forces(wall_law, n, x, y, z, radius, z_punch, wall_radius, wall_state, wall_overlap, wall_force, fx, fy,
                    fz, &punch_force, &bottom_force);
        if (punch_force > max_punch_force) max_punch_force = punch_force;
        if (step % OUTPUT_EVERY == 0) {
            const double time = time_step * (double)step;
            fprintf(out, "%d,%.16e,%.16e,%.16e,%.16e,%.16e\n", step, time, z_start - z_punch, punch_force, bottom_force,
                    kinetic_energy(n, mass, vx, vy, vz));
            const double pair_largest = largest_relative_overlap(npair, pair_overlap, pair_radius);
            const double wall_largest = largest_relative_overlap(NWALL * n, wall_overlap, wall_radius);
            if (pair_largest > max_pair_overlap) max_pair_overlap = pair_largest;
            if (wall_largest > max_wall_overlap) max_wall_overlap = wall_largest;
        }
        advance(n, mass, fx, fy, fz, vx, vy, vz, x, y, z);
    }
    fclose(out);

    printf("die_compaction (C): %d spheres, law %s\n", n, law_name);
    printf("  %d steps, %d pair-list builds\n", STEPS_DOWN + STEPS_UP + 1, rebuilds);
    printf("  max punch force %.5e N\n", max_punch_force);
    printf("  final displacement %.5e m, final punch force %.5e N\n", z_start - z_punch, punch_force);
    printf("  largest overlap / R*: sphere pairs %6.4f, walls %6.4f\n", max_pair_overlap, max_wall_overlap);
    /* As the FEM's sphere on a rigid flat (see die_compaction.f90): a pair of one material has delta_y/R* 4 times the
       flat's, so at the same delta/delta_y the FEM sphere's delta/R is the pair's delta/R* over 4. */
    printf("  as the FEM's sphere on a flat, delta/R: sphere pairs %6.4f, walls %6.4f\n", 0.25 * max_pair_overlap,
           max_wall_overlap);
    printf("  curve written to %s\n", output_path);
    epc_law_destroy(&pair_law);
    epc_law_destroy(&wall_law);
    return 0;
}
