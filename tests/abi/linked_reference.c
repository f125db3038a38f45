/*
 * epc_linked_reference — runs the scene of examples/user_subroutine with a user routine that calls epcontact
 * directly (linked, no dlopen, no function table, no Fortran), then
 *   1. checks the physics against closed forms of docs/physics.md (sphere on a rigid wall, Thornton 1997):
 *      elastic impacts (V_i ≤ V_y) rebound with e = 1 and reach the Hertz overlap (15 m V²/(16 E* √R))^{2/5};
 *      plastic ones reach δ_max = δ_y (1 + x) and rebound with e² = (1 + 1.5x)² / (√(1+x) (V_i/V_y)²), where
 *      (V_i/V_y)² = 1 + 2.5x + (15/8)x² and V_y = √(π⁵ R³ p_y⁵ / (30 m E*⁴)), p_y = 1.295 e^{0.736ν} σ_y;
 *   2. with --compare FILE, requires FILE (written by epc_usub_host --output) to be identical, line by line, to
 *      its own results: the dlopen path must give the same bits as the direct call.
 *
 *   epc_linked_reference [--compare FILE] [--contacts N] [--block N] [--nstate N]
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "epcontact/epcontact.h"
#include "explicit_solver.h"

static epc_law* law; /* created in main before the (single-threaded) run */

/* The same work as the user subroutines, as a direct call: copy stateOld → stateNew, then one batched update
 * on the block's Fortran-ordered state (structure of arrays). */
static void linked_vucontact(const int32_t* nblock, const int32_t* nstate, const int32_t* nprops,
                             const double* props, const int32_t* kinc, const double* overlap, const double* radius,
                             const double* state_old, double* state_new, double* force, double* stiffness,
                             int32_t* error_flag) {
    (void)nprops;
    (void)props;
    memcpy(state_new, state_old, sizeof(double) * (size_t)*nblock * (size_t)*nstate);
    epc_batch batch;
    epc_batch_init(&batch);
    batch.count = *nblock;
    batch.overlap = overlap;
    batch.effective_radius = radius;
    batch.state = state_new;
    batch.state_slot_stride = *nblock;
    batch.state_contact_stride = 1;
    batch.force = force;
    batch.stiffness = stiffness;
    *error_flag = epc_batch_update(law, &batch) == EPC_OK ? 0 : 1;
    if (*error_flag) fprintf(stderr, "reference: increment %d: %s\n", (int)*kinc, epc_last_error());
}

/* Deviation from the closed forms. Leapfrog with ~100 increments per contact time: measured 5e-5 (e), 2e-5 (δ_max). */
static const double restitution_tolerance = 5e-4, overlap_tolerance = 5e-4;

static int check_physics(const solver_scene* s, const solver_results* r) {
    const double E = s->props[0], nu = s->props[1], sigma_y = s->props[2], pi = 3.14159265358979323846;
    const double e_star = E / (1.0 - nu * nu);
    const double p_y = 1.295 * exp(0.736 * nu) * sigma_y;
    double worst_e = 0.0, worst_overlap = 0.0;
    int elastic = 0, plastic = 0, bad = 0;
    for (int32_t i = 0; i < s->contacts; ++i) {
        const double R = s->radius[i], m = s->mass[i], v = s->impact_velocity[i];
        const double v_y = sqrt(pow(pi, 5) * pow(R, 3) * pow(p_y, 5) / (30.0 * m * pow(e_star, 4)));
        double e_expected, overlap_expected;
        if (v <= v_y) {
            ++elastic;
            e_expected = 1.0;
            overlap_expected = pow(15.0 * m * v * v / (16.0 * e_star * sqrt(R)), 0.4);
        } else {
            ++plastic;
            const double ratio2 = (v / v_y) * (v / v_y);
            const double x = (-2.5 + sqrt(2.5 * 2.5 - 4.0 * 15.0 / 8.0 * (1.0 - ratio2))) / (2.0 * 15.0 / 8.0);
            e_expected = sqrt((1.0 + 1.5 * x) * (1.0 + 1.5 * x) / (sqrt(1.0 + x) * ratio2));
            const double delta_y = R * pow(pi * p_y / (2.0 * e_star), 2);
            overlap_expected = delta_y * (1.0 + x);
        }
        const double e = -r->velocity[i] / v;
        const double de = fabs(e - e_expected), dd = fabs(r->max_overlap[i] - overlap_expected) / overlap_expected;
        if (de > worst_e) worst_e = de;
        if (dd > worst_overlap) worst_overlap = dd;
        if (!(de <= restitution_tolerance && dd <= overlap_tolerance)) {
            if (++bad <= 5)
                printf("FAIL contact %d: V_i/V_y = %.3f, e = %.6f (closed form %.6f), max overlap %.6e m (%.6e)\n",
                       (int)i, v / v_y, e, e_expected, r->max_overlap[i], overlap_expected);
        }
    }
    printf("reference: %d elastic and %d plastic impacts; worst |e - closed form| = %.2e, worst relative overlap "
           "error = %.2e (tolerances %.0e, %.0e)\n",
           elastic, plastic, worst_e, worst_overlap, restitution_tolerance, overlap_tolerance);
    if (elastic == 0 || plastic == 0) {
        printf("FAIL: the scene must contain both elastic and plastic impacts\n");
        ++bad;
    }
    return bad == 0;
}

/* Compares two texts line by line and reports the first difference. */
static int same_text(const char* ours, const char* path) {
    FILE* theirs = fopen(path, "r");
    if (!theirs) {
        printf("FAIL: cannot read %s\n", path);
        return 0;
    }
    char* line = NULL;
    size_t capacity = 0;
    long number = 0;
    const char* cursor = ours;
    int same = 1;
    while (getline(&line, &capacity, theirs) != -1) {
        ++number;
        const char* end = strchr(cursor, '\n');
        const size_t length = end ? (size_t)(end - cursor) + 1 : strlen(cursor);
        if (length != strlen(line) || strncmp(cursor, line, length) != 0) {
            printf("FAIL: %s differs from the direct call at line %ld:\n  dlopen: %s  linked: %.*s", path, number,
                   line, (int)length, cursor);
            same = 0;
            break;
        }
        cursor += length;
    }
    if (same && *cursor) {
        printf("FAIL: %s ends at line %ld, the direct call has more\n", path, number);
        same = 0;
    }
    if (same) printf("reference: %s equals the direct call bit for bit (%ld lines)\n", path, number);
    free(line);
    fclose(theirs);
    return same;
}

int main(int argc, char** argv) {
    const char* compare = NULL;
    int32_t contacts = 1000, block = 128, nstate = 2;
    for (int i = 1; i < argc; ++i) {
        if (i + 1 < argc && strcmp(argv[i], "--compare") == 0) compare = argv[++i];
        else if (i + 1 < argc && strcmp(argv[i], "--contacts") == 0) contacts = atoi(argv[++i]);
        else if (i + 1 < argc && strcmp(argv[i], "--block") == 0) block = atoi(argv[++i]);
        else if (i + 1 < argc && strcmp(argv[i], "--nstate") == 0) nstate = atoi(argv[++i]);
        else {
            fprintf(stderr, "usage: %s [--compare FILE] [--contacts N] [--block N] [--nstate N]\n", argv[0]);
            return 2;
        }
    }
    solver_scene scene;
    if (solver_scene_create(&scene, contacts, block, nstate) != 0) return 2;
    epc_law_config config;
    epc_law_config_init(&config);
    config.law = EPC_LAW_THORNTON;
    config.second_body = EPC_BODY_RIGID_FLAT;
    config.material1.youngs_modulus = scene.props[0];
    config.material1.poisson_ratio = scene.props[1];
    config.material1.yield_stress = scene.props[2];
    if (epc_law_create(&config, &law) != EPC_OK) {
        printf("FAIL: %s\n", epc_last_error());
        return 1;
    }
    solver_results results;
    if (solver_run(&scene, linked_vucontact, 1, &results) != 0) return 1;

    int ok = check_physics(&scene, &results);
    if (compare) {
        char* text = NULL;
        size_t size = 0;
        FILE* memory = open_memstream(&text, &size);
        solver_write(&scene, &results, memory);
        fclose(memory);
        ok = same_text(text, compare) && ok;
        free(text);
    }
    solver_results_destroy(&results);
    solver_scene_destroy(&scene);
    epc_law_destroy(&law);
    return ok ? 0 : 1;
}
