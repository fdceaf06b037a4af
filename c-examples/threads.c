/*
 * Reentrancy: eight threads run different cases at once (soil impedance for each soil,
 * section coefficients at different frequencies, grounded equilibria at different drafts);
 * every result must equal, bit for bit, the same case run alone. No globals in the library.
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
    ssmlp_soil_preset(id % 4, &s);
    p.embedment_m = 0.1 * (round % 5);
    ssmlp_soil_impedance(&s, &p, 0.2 + 0.05 * round, &k);
    total += k.m[4][4].re + k.m[2][2].im;
    ssmlp_section_coefficients(&env, &shape, 0.3 + 0.1 * id + 0.01 * round, 0, &c);
    total += c.a33 + c.b22 + c.a44;
    memset(&g, 0, sizeof g);
    g.scenario = SSMLP_GROUNDING_SHELF;
    g.observation = SSMLP_OBSERVED_DRAFTS;
    g.x1_m = 24.0; g.x2_m = 27.0;
    g.draft_aft_m = 3.23 - 0.01 * id; g.draft_fwd_m = 1.74;
    if (ssmlp_ground_equilibrium(&hull, &loading, &env, &g, &eq, NULL) == SSMLP_STATUS_OK)
        total += eq.reaction_n + eq.reaction_x_m;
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
    ssmlp_environment_default(&env);
    ssmlp_hull_box(54.0, 18.0, 4.0, 41, &hull);
    ssmlp_loading_displacement(&hull, &env, 2.737, 2.737, 1, 2.0, gyr, &loading);
    for (i = 0; i < THREADS; i++) {
        jobs[i].id = i;
        if (pthread_create(&t[i], NULL, work, &jobs[i]) != 0) return 1;
    }
    for (i = 0; i < THREADS; i++) pthread_join(t[i], NULL);
    for (i = 0; i < THREADS; i++)
        for (r = 0; r < ROUNDS; r++)
            if (memcmp(&jobs[i].result[r], &(double){run_case(i, r)}, sizeof(double)) != 0) mismatches++;
    printf("threads=%d rounds=%d mismatches=%d\n", THREADS, ROUNDS, mismatches);
    return mismatches != 0;
}
