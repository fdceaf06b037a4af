/*
 * Peak stack use of each C entry point, measured by painting: each call runs in a thread
 * whose stack is a buffer filled with a pattern, and afterwards the deepest overwritten byte
 * tells how much was used (the "thread_baseline" entry is what the C library itself puts on a
 * thread's stack: its descriptor and TLS). Then the whole pipeline, the wave stage and the
 * time domain included (their workspaces and the model are the caller's, static here), runs
 * on only 64 KiB.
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
    ssmlp_soil_preset(SSMLP_SOIL_CLAY, &s, NULL);
    ssmlp_soil_impedance(&s, &p, 1.0, &k, NULL, NULL, NULL);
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
    ssmlp_lu6_solve(&a, b, 1, x, NULL, NULL);
    sink = x[0].re;
    return NULL;
}

static void *section(void *arg) {
    SsmlpSectionShape s = {18.0, 2.737, 49.3};
    SsmlpSectionCoefficients c;
    (void)arg;
    ssmlp_section_coefficients(&env, &s, 1.0, SSMLP_MAX_MULTIPOLES, &c, NULL, NULL);
    sink = c.a33;
    return NULL;
}

static void *setup(void *arg) {
    double gyr[3] = {6.3, 13.5, 13.5};
    (void)arg;
    ssmlp_hull_box(54.0, 18.0, 4.0, 41, &hull, NULL);
    ssmlp_loading_displacement(&hull, &env, 2.737, 2.737, 1, 2.0, gyr, &loading, NULL);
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
    ssmlp_still_water_loads(&hull, &loading, &env, &eq, shear, moment, SSMLP_MAX_STATIONS, &n, NULL, NULL);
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

/* The wave stage: its workspace and bulk outputs are the caller's (static here). */
static SsmlpWaveWorkspace ws;
static SsmlpCondition cond;
static SsmlpHydrodynamics hydro[4];
static SsmlpResponse resp[4];
static SsmlpSectionalLoads wl[4];
static const double omegas[2] = {0.6, 1.2}, headings[2] = {0.0, 1.5707963267948966};
static const SsmlpWaveGrid grid = {omegas, 2, headings, 2};

static void *wave_setup(void *arg) {
    SsmlpGrounding g;
    SsmlpEquilibrium eq;
    SsmlpSoil clay;
    (void)arg;
    memset(&g, 0, sizeof g);
    g.scenario = SSMLP_GROUNDING_SHELF;
    g.observation = SSMLP_OBSERVED_DRAFTS;
    g.x1_m = 24.0; g.x2_m = 27.0;
    g.draft_aft_m = 3.23; g.draft_fwd_m = 1.74;
    ssmlp_ground_equilibrium(&hull, &loading, &env, &g, &eq, NULL);
    ssmlp_soil_preset(SSMLP_SOIL_CLAY, &clay, NULL);
    ssmlp_wave_workspace_init(SSMLP_ABI_VERSION_MAJOR, sizeof ws, &ws, NULL);
    ssmlp_condition_grounded(&hull, &loading, &env, &eq, &clay, &cond, NULL);
    return NULL;
}

static void *wave_hydrodynamics(void *arg) {
    size_t n;
    (void)arg;
    ssmlp_wave_hydrodynamics(&hull, &cond, &grid, &ws, hydro, 4, &n, NULL, NULL);
    sink = hydro[0].added_mass[2][2];
    return NULL;
}

static void *wave_responses(void *arg) {
    size_t n;
    SsmlpComplex g[6];
    (void)arg;
    ssmlp_wave_responses(&hull, &cond, &grid, hydro, resp, 4, &n, NULL);
    ssmlp_wave_motion_at(&hull, &cond, &resp[0], 0.0, 0.0, 2.0, g, NULL);
    sink = g[2].re;
    return NULL;
}

static void *wave_loads(void *arg) {
    size_t n;
    (void)arg;
    SsmlpWaveSweep sweep = {grid, hydro, resp, {NULL, 0, NULL, 0}};
    ssmlp_wave_loads(&hull, &loading, &cond, &sweep, 2.7, &ws, wl, 4, &n, NULL);
    sink = wl[0].vertical_moment[20].re;
    return NULL;
}

/* The recorded path: the sweep with its record (up to 64 stations x 2 x 2), then the loads. */
static SsmlpStripRecord strips[256];
static SsmlpStationForce forces[256];

static void *wave_recorded(void *arg) {
    size_t n, ls = 0, lf = 0;
    (void)arg;
    ssmlp_wave_record_lengths(hull.n_stations, 2, 2, &ls, &lf, NULL);
    SsmlpWaveRecord record = {strips, 256, forces, 256};
    ssmlp_wave_hydrodynamics(&hull, &cond, &grid, &ws, hydro, 4, &n, &record, NULL);
    record.n_strips = ls;
    record.n_forces = lf;
    SsmlpWaveSweep sweep = {grid, hydro, resp, record};
    ssmlp_wave_loads(&hull, &loading, &cond, &sweep, 2.7, NULL, wl, 4, &n, NULL);
    sink = wl[0].vertical_moment[20].re;
    return NULL;
}

static void *statistics(void *arg) {
    double om[40], rao[40], hs = 0.0;
    uint32_t found = 0;
    SsmlpSpectrum sea = {SSMLP_SPECTRUM_JONSWAP, 0, 2.0, 8.0, 3.3, 0.0};
    SsmlpStatistics st;
    int i;
    (void)arg;
    for (i = 0; i < 40; i++) { om[i] = 0.1 + 0.1 * i; rao[i] = 1.0 / (1.0 + (om[i] - 1.0) * (om[i] - 1.0)); }
    ssmlp_response_statistics(om, rao, 40, &sea, NULL, NULL, 0, 9.81, 10800.0, &st, NULL);
    ssmlp_hs_at_design(om, rao, 40, &sea, 9.81, 10800.0, SSMLP_STATISTIC_MOST_PROBABLE_MAX, -0.5, -3.0,
                       20.0, &hs, &found, NULL);
    sink = st.rms + hs;
    return NULL;
}

/* The time domain: a model of the grounded condition (close-fit sections) in one regular
   beam wave on the smallest kernel grid, then a simulation of it. Model and scratch are the
   caller's (static here). */
static SsmlpSimBuildWorkspace build_ws;
static SsmlpSimModel model;
static SsmlpSimulation sim;
static int32_t simulation_status; /* the last time-domain call's: a refused call measures nothing */

static void *simulation_build(void *arg) {
    SsmlpSimSea sea = {.kind = SSMLP_SIM_SEA_REGULAR, .amplitude_m = 0.5, .omega_rad_s = 0.8};
    SsmlpSimSetup setup = {.heading_rad = 1.5707963267948966, .axis_z_m = 2.7, .n_kernel = 8,
                           .n_cuts = 1, .cuts = {20}};
    (void)arg;
    ssmlp_sim_build_workspace_init(SSMLP_ABI_VERSION_MAJOR, sizeof build_ws, &build_ws, NULL);
    simulation_status = ssmlp_sim_model_build(SSMLP_ABI_VERSION_MAJOR, sizeof model, &hull, &loading,
                                              &cond, &sea, &setup, &ws, &build_ws, &model, NULL);
    return NULL;
}

static void *simulation_run(void *arg) {
    SsmlpSimModelInfo info;
    SsmlpSimSample s;
    SsmlpSimResults r;
    (void)arg;
    ssmlp_sim_model_info(&model, 600.0, &info, NULL);
    simulation_status |= ssmlp_simulation_init(SSMLP_ABI_VERSION_MAJOR, sizeof sim, &model, 0.0, 1.0, 1,
                                               &sim, NULL);
    simulation_status |= ssmlp_simulation_step(&model, &sim, 200, &s, NULL);
    simulation_status |= ssmlp_simulation_results(&model, &sim, &r, NULL);
    sink = s.motion[2] + r.motion[2].std_dev + info.default_step_s;
    return NULL;
}

static void *nothing(void *arg) { return arg; }

static void *everything(void *arg) {
    setup(arg); soil(arg); lu(arg); section(arg); statics(arg); tide(arg); surge(arg);
    wave_setup(arg); wave_hydrodynamics(arg); wave_responses(arg); wave_loads(arg); wave_recorded(arg);
    statistics(arg); simulation_build(arg); simulation_run(arg);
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
        {"surge_damping", surge}, {"wave_condition_and_workspace", wave_setup},
        {"wave_hydrodynamics", wave_hydrodynamics}, {"wave_responses_and_motion_at", wave_responses},
        {"wave_loads", wave_loads}, {"wave_recorded_sweep_and_loads", wave_recorded},
        {"spectra_statistics_and_design_hs", statistics},
        {"simulation_model_build", simulation_build}, {"simulation_init_step_results", simulation_run},
        {"everything", everything}};
    size_t i;
    ssmlp_environment_default(&env, NULL);
    setup(NULL); /* fill the static hull and loading the statics entries use */
    wave_setup(NULL);
    wave_hydrodynamics(NULL);
    wave_responses(NULL);
    simulation_build(NULL);
    for (i = 0; i < sizeof entries / sizeof entries[0]; i++)
        printf("entry=%s stack_bytes=%ld\n", entries[i].name, measure(entries[i].f, BIG));
    /* The whole pipeline on a 64 KiB stack (PTHREAD_STACK_MIN permitting). */
    fflush(stdout);
    printf("small_stack=65536 peak=%ld\n", measure(everything, 65536));
    printf("simulation_status=%d\n", (int)simulation_status);
    return 0;
}
