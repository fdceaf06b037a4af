/*
 * Peak stack use of each C entry point, measured by painting: each call runs in a thread
 * whose stack is a buffer filled with a pattern, and afterwards the deepest overwritten byte
 * tells how much was used (the "thread_baseline" entry is what the C library itself puts on a
 * thread's stack: its descriptor and TLS). Then the whole pipeline runs on only 64 KiB.
 */
#define _POSIX_C_SOURCE 200112L
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "ssmlp.h"

#define PAINT 0xA5
#define BIG (1024 * 1024)

static SsmlpHull hull;
static SsmlpLoading loading;
static SsmlpEnvironment env;
static volatile double sink;

static void *soil(void *arg) {
    SsmlpSoil s;
    SsmlpContactPatch p = {3.048, 18.0, 0.3, 25.0, 0.0, -2.0};
    SsmlpMat6 k;
    (void)arg;
    ssmlp_soil_preset(SSMLP_SOIL_CLAY, &s);
    ssmlp_soil_impedance(&s, &p, 1.0, &k);
    sink = k.m[2][2].re;
    return NULL;
}

static void *lu(void *arg) {
    SsmlpMat6 a;
    SsmlpComplex b[6], x[6];
    int i, j;
    (void)arg;
    for (i = 0; i < 6; i++) {
        b[i].re = 1.0; b[i].im = 0.0;
        for (j = 0; j < 6; j++) { a.m[i][j].re = (i == j) ? 4.0 : 0.5; a.m[i][j].im = 0.1; }
    }
    ssmlp_lu6_solve(&a, b, x);
    sink = x[0].re;
    return NULL;
}

static void *section(void *arg) {
    SsmlpSectionShape s = {18.0, 2.737, 49.3};
    SsmlpSectionCoefficients c;
    (void)arg;
    ssmlp_section_coefficients(&env, &s, 1.0, SSMLP_MAX_MULTIPOLES, &c);
    sink = c.a33;
    return NULL;
}

static void *setup(void *arg) {
    double gyr[3] = {6.3, 13.5, 13.5};
    (void)arg;
    ssmlp_hull_box(54.0, 18.0, 4.0, 41, &hull);
    ssmlp_loading_displacement(&hull, &env, 2.737, 2.737, 1, 2.0, gyr, &loading);
    return NULL;
}

static void *statics(void *arg) {
    SsmlpGrounding g;
    SsmlpEquilibrium eq;
    double shear[SSMLP_MAX_STATIONS], moment[SSMLP_MAX_STATIONS];
    size_t n;
    (void)arg;
    memset(&g, 0, sizeof g);
    g.scenario = SSMLP_GROUNDING_SHELF;
    g.observation = SSMLP_OBSERVED_DRAFTS;
    g.x1_m = 24.0; g.x2_m = 27.0;
    g.draft_aft_m = 3.23; g.draft_fwd_m = 1.74;
    ssmlp_ground_equilibrium(&hull, &loading, &env, &g, &eq, NULL);
    ssmlp_still_water_loads(&hull, &loading, &env, &eq, shear, moment, SSMLP_MAX_STATIONS, &n, NULL);
    sink = moment[20];
    return NULL;
}

static void *tide(void *arg) {
    SsmlpGrounding g;
    double rises[3] = {0.0, 0.1, 0.2}, r[3], refloat;
    (void)arg;
    memset(&g, 0, sizeof g);
    g.scenario = SSMLP_GROUNDING_PINNACLE;
    g.observation = SSMLP_OBSERVED_DEPTHS;
    g.x1_m = 25.0; g.contact_length_m = 3.0; g.depth1_m = 2.2;
    ssmlp_tide_reaction(&hull, &loading, &env, &g, rises, 3, r, &refloat, NULL);
    sink = r[1];
    return NULL;
}

static void *surge(void *arg) {
    double x[5] = {-27.0, -13.5, 0.0, 13.5, 27.0}, b;
    SsmlpSectionShape s[5];
    int i;
    (void)arg;
    for (i = 0; i < 5; i++) { s[i].beam_m = 18.0; s[i].draft_m = 2.737; s[i].area_m2 = 49.3; }
    ssmlp_surge_damping(&env, x, s, 5, 0.8, &b, NULL);
    sink = b;
    return NULL;
}

static void *nothing(void *arg) { return arg; }

static void *everything(void *arg) {
    setup(arg); soil(arg); lu(arg); section(arg); statics(arg); tide(arg); surge(arg);
    return NULL;
}

/* Run f on a painted stack of `size` bytes; return the peak use in bytes (-1 on failure). */
static long measure(void *(*f)(void *), size_t size) {
    unsigned char *stack = malloc(size);
    pthread_attr_t attr;
    pthread_t t;
    size_t i;
    if (!stack) return -1;
    memset(stack, PAINT, size);
    pthread_attr_init(&attr);
    if (pthread_attr_setstack(&attr, stack, size) != 0) { free(stack); return -1; }
    if (pthread_create(&t, &attr, f, NULL) != 0) { free(stack); return -1; }
    pthread_join(t, NULL);
    pthread_attr_destroy(&attr);
    for (i = 0; i < size && stack[i] == PAINT; i++) {}
    free(stack);
    return (long)(size - i);
}

int main(void) {
    static const struct { const char *name; void *(*f)(void *); } entries[] = {
        {"thread_baseline", nothing}, {"soil_impedance", soil}, {"lu6_solve", lu},
        {"section_coefficients_n60", section}, {"hull_and_loading_setup", setup},
        {"equilibrium_and_still_water_loads", statics}, {"tide_reaction", tide},
        {"surge_damping", surge}, {"everything", everything}};
    size_t i;
    ssmlp_environment_default(&env);
    setup(NULL); /* fill the static hull and loading the statics entries use */
    for (i = 0; i < sizeof entries / sizeof entries[0]; i++)
        printf("entry=%s stack_bytes=%ld\n", entries[i].name, measure(entries[i].f, BIG));
    /* The whole pipeline on a 64 KiB stack (PTHREAD_STACK_MIN permitting). */
    fflush(stdout);
    printf("small_stack=65536 peak=%ld\n", measure(everything, 65536));
    return 0;
}
