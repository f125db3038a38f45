/* The stand-in explicit solver: scene, time loop over blocks, threads, output. See explicit_solver.h. */
#define _POSIX_C_SOURCE 200809L

#include "explicit_solver.h"

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

/* Steel spheres, hard enough to stay elastic at the slowest impacts and to yield at the others: with p_y ≈ 1.6 σ_y
 * the yield velocity on a rigid wall is V_y ≈ 0.04 m/s, so 0.02–2 m/s spans V_i/V_y ≈ 0.5 … 50. */
static const double youngs_modulus = 200e9, poisson_ratio = 0.3, yield_stress = 1e9, steel_density = 7850.0;
static const double slowest = 0.02, fastest = 2.0;                  /* m/s */
static const double pi = 3.14159265358979323846;
static const double smallest_radius = 1e-3, largest_radius = 2e-3; /* m */
/* Leapfrog resolves a contact with ~100 increments per Hertz contact time to ~1e-4 in restitution. */
static const double increments_per_contact_time = 100.0;
/* Plastic contacts last longer than elastic ones of the same speed; three Hertz times are ample for all. */
static const double simulated_contact_times = 3.0;

int solver_scene_create(solver_scene* s, int32_t contacts, int32_t block_size, int32_t nstate) {
    memset(s, 0, sizeof *s);
    if (contacts <= 0 || block_size <= 0 || nstate < 0) return -1;
    s->contacts = contacts;
    s->block_size = block_size;
    s->nstate = nstate;
    s->props[0] = youngs_modulus;
    s->props[1] = poisson_ratio;
    s->props[2] = yield_stress;
    s->density = steel_density;
    s->radius = malloc(sizeof(double) * (size_t)contacts);
    s->mass = malloc(sizeof(double) * (size_t)contacts);
    s->impact_velocity = malloc(sizeof(double) * (size_t)contacts);
    if (!s->radius || !s->mass || !s->impact_velocity) {
        solver_scene_destroy(s);
        return -1;
    }
    /* The solver's own stable-increment estimate: the Hertz contact time t_H = 2.868 (m²/(R E*² v))^{1/5} of a
     * sphere on a rigid wall, E* = E/(1 − ν²). */
    const double effective_modulus = youngs_modulus / (1.0 - poisson_ratio * poisson_ratio);
    double shortest = INFINITY, longest = 0.0;
    for (int32_t i = 0; i < contacts; ++i) {
        /* Radii cycle through 7 sizes; speeds are spread log-uniformly by the golden-ratio sequence so that every
         * block mixes elastic and plastic contacts. */
        s->radius[i] = smallest_radius + (largest_radius - smallest_radius) * (double)(i % 7) / 6.0;
        const double spread = fmod((double)i * 0.6180339887498949, 1.0);
        s->impact_velocity[i] = slowest * pow(fastest / slowest, spread);
        s->mass[i] = s->density * 4.0 / 3.0 * pi * pow(s->radius[i], 3);
        const double contact_time =
            2.868 * pow(s->mass[i] * s->mass[i] /
                            (s->radius[i] * effective_modulus * effective_modulus * s->impact_velocity[i]),
                        0.2);
        if (contact_time < shortest) shortest = contact_time;
        if (contact_time > longest) longest = contact_time;
    }
    s->time_step = shortest / increments_per_contact_time;
    s->increments = (int32_t)ceil(simulated_contact_times * longest / s->time_step);
    return 0;
}

void solver_scene_destroy(solver_scene* s) {
    free(s->radius);
    free(s->mass);
    free(s->impact_velocity);
    s->radius = s->mass = s->impact_velocity = NULL;
}

void solver_results_destroy(solver_results* r) {
    free(r->velocity);
    free(r->max_overlap);
    free(r->max_force);
    free(r->state);
    memset(r, 0, sizeof *r);
}

/* What the threads share. Each thread owns the blocks b ≡ thread (mod threads), and within them every array slot,
 * so the only shared writes are the error report (under the mutex) and the stop flag. */
typedef struct shared_run {
    const solver_scene* scene;
    vucontact_fn* routine;
    solver_results* results;
    int32_t threads;
    double* overlap;
    double* force;
    double* stiffness;
    double* state[2]; /* stateOld/stateNew of increment k are state[k % 2] and state[(k + 1) % 2] */
    pthread_mutex_t gate_mutex; /* the start gate: workers wait until `go` is 1 (run) or -1 (abandon) */
    pthread_cond_t gate;
    int go;
    pthread_mutex_t error_mutex;
    atomic_int stop;
} shared_run;

typedef struct worker_args {
    shared_run* run;
    int32_t thread;
} worker_args;

static void* worker(void* arg) {
    const worker_args* w = arg;
    shared_run* run = w->run;
    const solver_scene* s = run->scene;
    solver_results* r = run->results;
    const int32_t nprops = SOLVER_NPROPS, nstate = s->nstate;
    const int32_t blocks = (s->contacts + s->block_size - 1) / s->block_size;
    const double dt = s->time_step;

    /* Start together, so that the very first calls of the user routine (its one-time setup) really race. */
    pthread_mutex_lock(&run->gate_mutex);
    while (run->go == 0) pthread_cond_wait(&run->gate, &run->gate_mutex);
    const int go = run->go;
    pthread_mutex_unlock(&run->gate_mutex);
    if (go < 0) return NULL;
    for (int32_t kinc = 0; kinc < s->increments; ++kinc) {
        if (atomic_load(&run->stop)) break;
        const double* state_old = run->state[kinc % 2];
        double* state_new = run->state[(kinc + 1) % 2];
        for (int32_t b = w->thread; b < blocks; b += run->threads) {
            const int32_t first = b * s->block_size;
            const int32_t nblock = s->contacts - first < s->block_size ? s->contacts - first : s->block_size;
            /* A block's state is its own (nblock × nstate) Fortran-ordered array inside the solver's storage. */
            const size_t state_offset = (size_t)first * (size_t)nstate;
            int32_t error_flag = 0;
            run->routine(&nblock, &nstate, &nprops, s->props, &kinc, run->overlap + first, s->radius + first,
                         state_old + state_offset, state_new + state_offset, run->force + first,
                         run->stiffness + first, &error_flag);
            if (error_flag != 0) {
                pthread_mutex_lock(&run->error_mutex);
                if (r->error_flag == 0) {
                    r->error_flag = error_flag;
                    r->error_increment = kinc;
                    r->error_first_contact = first;
                }
                pthread_mutex_unlock(&run->error_mutex);
                atomic_store(&run->stop, 1);
                return NULL;
            }
            /* Leapfrog: the force at δ_k gives the velocity of the next half step, which moves the sphere. */
            for (int32_t i = first; i < first + nblock; ++i) {
                r->velocity[i] -= run->force[i] / s->mass[i] * dt;
                run->overlap[i] += r->velocity[i] * dt;
                if (run->overlap[i] > r->max_overlap[i]) r->max_overlap[i] = run->overlap[i];
                if (run->force[i] > r->max_force[i]) r->max_force[i] = run->force[i];
            }
        }
    }
    return NULL;
}

int solver_run(const solver_scene* s, vucontact_fn* routine, int32_t threads, solver_results* r) {
    memset(r, 0, sizeof *r);
    if (threads < 1) return -1;
    const size_t n = (size_t)s->contacts, state_count = n * (size_t)s->nstate;
    shared_run run;
    memset(&run, 0, sizeof run);
    run.scene = s;
    run.routine = routine;
    run.results = r;
    run.threads = threads;
    run.overlap = calloc(n, sizeof(double));
    run.force = calloc(n, sizeof(double));
    run.stiffness = calloc(n, sizeof(double));
    /* Zero state = a fresh contact (the epcontact convention, and what a solver zero-fills its state with). */
    run.state[0] = calloc(state_count + 1, sizeof(double));
    run.state[1] = calloc(state_count + 1, sizeof(double));
    r->velocity = malloc(n * sizeof(double));
    r->max_overlap = calloc(n, sizeof(double));
    r->max_force = calloc(n, sizeof(double));
    r->state = calloc(state_count + 1, sizeof(double));
    worker_args* args = calloc((size_t)threads, sizeof *args);
    pthread_t* ids = calloc((size_t)threads, sizeof *ids);
    int status = -1;
    if (!run.overlap || !run.force || !run.stiffness || !run.state[0] || !run.state[1] || !r->velocity ||
        !r->max_overlap || !r->max_force || !r->state || !args || !ids)
        goto done;
    memcpy(r->velocity, s->impact_velocity, n * sizeof(double));
    atomic_init(&run.stop, 0);
    pthread_mutex_init(&run.error_mutex, NULL);
    pthread_mutex_init(&run.gate_mutex, NULL);
    pthread_cond_init(&run.gate, NULL);
    int32_t started = 1; /* the calling thread is thread 0 */
    for (int32_t t = 0; t < threads; ++t) {
        args[t].run = &run;
        args[t].thread = t;
    }
    while (started < threads && pthread_create(&ids[started], NULL, worker, &args[started]) == 0) ++started;
    pthread_mutex_lock(&run.gate_mutex);
    run.go = started == threads ? 1 : -1;
    pthread_cond_broadcast(&run.gate);
    pthread_mutex_unlock(&run.gate_mutex);
    worker(&args[0]);
    for (int32_t t = 1; t < started; ++t) pthread_join(ids[t], NULL);
    if (started == threads) status = 0;
    pthread_cond_destroy(&run.gate);
    pthread_mutex_destroy(&run.gate_mutex);
    pthread_mutex_destroy(&run.error_mutex);
    if (status == 0) {
        memcpy(r->state, run.state[s->increments % 2], state_count * sizeof(double));
        status = r->error_flag != 0 ? 1 : 0;
    }
done:
    free(run.overlap);
    free(run.force);
    free(run.stiffness);
    free(run.state[0]);
    free(run.state[1]);
    free(args);
    free(ids);
    if (status < 0) solver_results_destroy(r);
    return status;
}

void solver_write(const solver_scene* s, const solver_results* r, FILE* out) {
    fprintf(out, "# contact radius_m impact_velocity_m_s final_velocity_m_s max_overlap_m max_force_N state[0..%d]\n",
            (int)s->nstate - 1);
    for (int32_t i = 0; i < s->contacts; ++i) {
        fprintf(out, "%d %a %a %a %a %a", (int)i, s->radius[i], s->impact_velocity[i], r->velocity[i],
                r->max_overlap[i], r->max_force[i]);
        /* State variable k of contact i, in the block layout the solver keeps. */
        const int32_t first = i / s->block_size * s->block_size;
        const int32_t nblock = s->contacts - first < s->block_size ? s->contacts - first : s->block_size;
        for (int32_t k = 0; k < s->nstate; ++k)
            fprintf(out, " %a", r->state[(size_t)first * (size_t)s->nstate + (size_t)(i - first) + (size_t)k * (size_t)nblock]);
        fputc('\n', out);
    }
}
