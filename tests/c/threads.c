/*
 * Reentrancy: eight threads run different cases at once (soil impedance for each soil,
 * section coefficients at different frequencies, grounded equilibria at different drafts, and
 * every eighth round the wave stage of a small grounded barge, each thread with its own
 * workspace); every result must equal, bit for bit, the same case run alone. No globals in
 * the library.
 */
#define _POSIX_C_SOURCE 200112L
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include "ssmlp.h"

#define THREADS 8
#define ROUNDS 40

static SsmlpHull hull;
static SsmlpLoading loading;
static SsmlpEnvironment env;
/* The wave stage: a 9-station barge (quick under valgrind), one workspace per thread. */
static SsmlpHull small;
static SsmlpLoading small_loading;
static SsmlpWaveWorkspace ws[THREADS];
static int wave_failures; /* the program's counter (atomic adds), not the library's */

static double waves(int id, int round) {
    SsmlpGrounding g;
    SsmlpEquilibrium eq;
    SsmlpCondition cond;
    SsmlpSoil soil;
    SsmlpHydrodynamics h;
    SsmlpResponse r;
    SsmlpSectionalLoads l;
    double omega = 0.4 + 0.05 * round, heading = 0.3 * id;
    size_t n;
    memset(&g, 0, sizeof g);
    g.scenario = SSMLP_GROUNDING_SHELF;
    g.observation = SSMLP_OBSERVED_DRAFTS;
    g.x1_m = 24.0; g.x2_m = 27.0;
    g.draft_aft_m = 3.23; g.draft_fwd_m = 1.74; /* the cases differ by soil, frequency, heading */
    if (ssmlp_ground_equilibrium(&small, &small_loading, &env, &g, &eq, NULL) != SSMLP_STATUS_OK) return -1.0;
    ssmlp_soil_preset(id % 4, &soil, NULL);
    if (ssmlp_condition_grounded(&small, &small_loading, &env, &eq, &soil, &cond, NULL) != SSMLP_STATUS_OK)
        return -2.0;
    /* Both section methods, each thread with its own workspace: close-fit (the builders'
       choice) in the first round, Lewis after it (quick under valgrind). */
    if (round > 0) cond.sections = SSMLP_SECTIONS_LEWIS;
    SsmlpWaveGrid grid = {&omega, 1, &heading, 1};
    if (ssmlp_wave_hydrodynamics(&small, &cond, &grid, &ws[id], &h, 1, &n, NULL, NULL) != SSMLP_STATUS_OK)
        return -3.0;
    if (ssmlp_wave_responses(&small, &cond, &grid, &h, &r, 1, &n, NULL) != SSMLP_STATUS_OK) return -4.0;
    SsmlpWaveSweep sweep = {grid, &h, &r, {NULL, 0, NULL, 0}};
    if (ssmlp_wave_loads(&small, &small_loading, &cond, &sweep, 2.7, &ws[id], &l, 1, &n, NULL) != SSMLP_STATUS_OK)
        return -5.0;
    return r.motion[2].re + r.motion[4].im + l.vertical_moment[4].re + r.contact_force[0][2].im;
}

typedef struct { int id; double result[ROUNDS]; } Job;

static double run_case(int id, int round) {
    SsmlpSoil s;
    SsmlpContactPatch p = {3.048, 18.0, 0.3, 25.0, 0.0, -2.0};
    SsmlpMat6 k;
    SsmlpSectionShape shape = {18.0, 2.737, 49.3};
    SsmlpSectionCoefficients c;
    SsmlpGrounding g;
    SsmlpEquilibrium eq;
    double total = 0.0;
    ssmlp_soil_preset(id % 4, &s, NULL);
    p.embedment_m = 0.1 * (round % 5);
    ssmlp_soil_impedance(&s, &p, 0.2 + 0.05 * round, &k, NULL, NULL, NULL);
    total += k.m[4][4].re + k.m[2][2].im;
    ssmlp_section_coefficients(&env, &shape, 0.3 + 0.1 * id + 0.01 * round, 0, &c, NULL, NULL);
    total += c.a33 + c.b22 + c.a44;
    memset(&g, 0, sizeof g);
    g.scenario = SSMLP_GROUNDING_SHELF;
    g.observation = SSMLP_OBSERVED_DRAFTS;
    g.x1_m = 24.0; g.x2_m = 27.0;
    g.draft_aft_m = 3.23 - 0.01 * id; g.draft_fwd_m = 1.74;
    if (ssmlp_ground_equilibrium(&hull, &loading, &env, &g, &eq, NULL) == SSMLP_STATUS_OK)
        total += eq.reaction_n + eq.reaction_x_m;
    if (round % 8 == 0) {
        double w = waves(id, round);
        if (w == -1.0 || w == -2.0 || w == -3.0 || w == -4.0 || w == -5.0)
            __atomic_fetch_add(&wave_failures, 1, __ATOMIC_RELAXED);
        total += w;
    }
    return total;
}

static void *work(void *arg) {
    Job *j = arg;
    int r;
    for (r = 0; r < ROUNDS; r++) j->result[r] = run_case(j->id, r);
    return NULL;
}

int main(void) {
    pthread_t t[THREADS];
    Job jobs[THREADS];
    double gyr[3] = {6.3, 13.5, 13.5};
    int i, r, mismatches = 0;
    ssmlp_environment_default(&env, NULL);
    ssmlp_hull_box(54.0, 18.0, 4.0, 41, &hull, NULL);
    ssmlp_loading_displacement(&hull, &env, 2.737, 2.737, 1, 2.0, gyr, &loading, NULL);
    ssmlp_hull_box(54.0, 18.0, 4.0, 9, &small, NULL);
    ssmlp_loading_displacement(&small, &env, 2.737, 2.737, 1, 2.0, gyr, &small_loading, NULL);
    for (i = 0; i < THREADS; i++)
        if (ssmlp_wave_workspace_init(SSMLP_ABI_VERSION_MAJOR, sizeof ws[i], &ws[i], NULL) != SSMLP_STATUS_OK) return 1;
    for (i = 0; i < THREADS; i++) {
        jobs[i].id = i;
        if (pthread_create(&t[i], NULL, work, &jobs[i]) != 0) return 1;
    }
    for (i = 0; i < THREADS; i++) pthread_join(t[i], NULL);
    for (i = 0; i < THREADS; i++)
        for (r = 0; r < ROUNDS; r++)
            if (memcmp(&jobs[i].result[r], &(double){run_case(i, r)}, sizeof(double)) != 0) mismatches++;
    printf("threads=%d rounds=%d mismatches=%d wave_failures=%d\n", THREADS, ROUNDS, mismatches,
           wave_failures);
    return mismatches != 0 || wave_failures != 0;
}
