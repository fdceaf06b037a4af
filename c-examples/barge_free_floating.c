/*
 * The paper's box barge (177.15 ft x 59.06 ft x 13.153 ft) free floating at 8.98 ft level, in
 * deep water or, with argv[1], in water that many metres deep (close-fit sections, the
 * builders' choice): mass = displaced mass, centre of gravity on the waterline at midships, radii
 * of gyration 0.35 B in roll and 0.25 L in pitch and yaw, no viscous damping. Motion RAOs at
 * the centre of gravity for omega = 0.1 ... 4.0 rad/s in steps of 0.05 and headings 0, 30, 60,
 * 90 and 180 degrees (direction the waves travel, from the bow: 180 = head seas), per unit
 * wave amplitude (m/m, rad/m). One line per frequency and heading.
 *
 * The whole wave stage runs through the C ABI: condition -> hydrodynamics (each section
 * prepared once for the grid) -> responses -> motion at the centre of gravity. No heap: the
 * large buffers are static.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "ssmlp.h"

#define FT SSMLP_FOOT_M
#define N_OMEGA 79
#define N_HEADING 5

static SsmlpHull hull;
static SsmlpLoading loading;
static SsmlpWaveWorkspace ws;
static SsmlpHydrodynamics hydro[N_OMEGA * N_HEADING];
static SsmlpResponse resp[N_OMEGA * N_HEADING];

static double amplitude(const SsmlpComplex *z) { return hypot(z->re, z->im); }

int main(int argc, char **argv) {
    static const double headings_deg[N_HEADING] = {0.0, 30.0, 60.0, 90.0, 180.0};
    const double pi = 3.14159265358979323846;
    SsmlpEnvironment env;
    SsmlpCondition cond;
    SsmlpDiagnostics diag;
    double omegas[N_OMEGA], headings[N_HEADING], gyr[3];
    double length = 177.15 * FT, breadth = 59.06 * FT, draft = 8.98 * FT;
    size_t n = 0, i, j;
    int32_t st;

    for (i = 0; i < N_OMEGA; i++) omegas[i] = 0.1 + 0.05 * (double)i;
    for (j = 0; j < N_HEADING; j++) headings[j] = headings_deg[j] * pi / 180.0;
    SsmlpWaveGrid grid = {.omegas_rad_s = omegas, .n_omegas = N_OMEGA, .headings_rad = headings, .n_headings = N_HEADING};
    ssmlp_environment_default(&env, NULL);
    if (argc > 1) env.water_depth_m = strtod(argv[1], NULL);
    st = ssmlp_hull_box(length, breadth, 13.153 * FT, 41, &hull, NULL);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "hull: %s\n", ssmlp_status_str(st)); return 1; }
    gyr[0] = 0.35 * breadth;
    gyr[1] = 0.25 * length;
    gyr[2] = 0.25 * length;
    /* Mass = displaced mass at 8.98 ft, spread uniformly; KG = the draft (G on the waterline). */
    st = ssmlp_loading_displacement(&hull, &env, draft, draft, 1, draft, gyr, &loading, NULL);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "loading: %s\n", ssmlp_status_str(st)); return 1; }
    st = ssmlp_condition_floating(&hull, &loading, &env, draft, draft, &cond, &diag);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "condition: %s\n", ssmlp_status_str(st)); return 1; }
    st = ssmlp_wave_workspace_init(SSMLP_ABI_VERSION_MAJOR, sizeof ws, &ws, NULL);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "workspace: %s\n", ssmlp_status_str(st)); return 1; }
    st = ssmlp_wave_hydrodynamics(&hull, &cond, &grid, &ws, hydro, N_OMEGA * N_HEADING, &n, NULL, &diag);
    if (st != SSMLP_STATUS_OK) {
        fprintf(stderr, "hydrodynamics: %s (arg %u index %u value %g)\n", ssmlp_status_str(st),
                diag.arg_index, diag.index, diag.value);
        return 1;
    }
    st = ssmlp_wave_responses(&hull, &cond, &grid, hydro, resp, N_OMEGA * N_HEADING, &n, &diag);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "responses: %s\n", ssmlp_status_str(st)); return 1; }
    for (i = 0; i < N_OMEGA; i++) {
        for (j = 0; j < N_HEADING; j++) {
            SsmlpComplex g[6];
            const SsmlpResponse *r = &resp[i * N_HEADING + j];
            st = ssmlp_wave_motion_at(&hull, &cond, r, cond.body.cog_x_m, 0.0, cond.body.cog_z_m, g, NULL);
            if (st != SSMLP_STATUS_OK) { fprintf(stderr, "motion: %s\n", ssmlp_status_str(st)); return 1; }
            printf("omega=%.2f heading_deg=%.0f surge=%.6e sway=%.6e heave=%.6e roll=%.6e pitch=%.6e "
                   "yaw=%.6e\n",
                   omegas[i], headings_deg[j], amplitude(&g[0]), amplitude(&g[1]), amplitude(&g[2]),
                   amplitude(&g[3]), amplitude(&g[4]), amplitude(&g[5]));
        }
    }
    return 0;
}
