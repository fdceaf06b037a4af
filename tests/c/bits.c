/*
 * Results printed exactly (C99 %a, every bit of the double) for cross-platform comparison:
 * the paper barge's soil impedance, section coefficients at a few frequencies, and its
 * grounded equilibrium and still-water moments. ARM runs are compared with x86_64 by text.
 */
#include <stdio.h>
#include "ssmlp.h"

static SsmlpHull hull;
static SsmlpLoading loading;

int main(void) {
    SsmlpEnvironment env;
    SsmlpSoil soil;
    SsmlpContactPatch patch = {10.0 * SSMLP_FOOT_M, 59.06 * SSMLP_FOOT_M, 1.0 * SSMLP_FOOT_M,
                               83.5 * SSMLP_FOOT_M, 0.0, -6.58 * SSMLP_FOOT_M};
    SsmlpMat6 k;
    SsmlpSectionShape mid = {59.06 * SSMLP_FOOT_M, 8.98 * SSMLP_FOOT_M, 59.06 * 8.98 * SSMLP_FOOT_M * SSMLP_FOOT_M};
    SsmlpSectionCoefficients c;
    SsmlpGrounding g = {0};
    SsmlpEquilibrium eq;
    double gyr[3] = {6.3, 13.5, 13.5}, shear[SSMLP_MAX_STATIONS], moment[SSMLP_MAX_STATIONS];
    size_t n, i;
    int j;
    ssmlp_environment_default(&env, NULL);
    ssmlp_soil_preset(SSMLP_SOIL_CLAY, &soil, NULL);
    ssmlp_soil_impedance(&soil, &patch, 1.0, &k, NULL, NULL, NULL);
    for (j = 0; j < 6; j++) printf("k%d%d %a %a\n", j + 1, j + 1, k.m[j][j].re, k.m[j][j].im);
    printf("k35 %a k15 %a\n", k.m[2][4].re, k.m[0][4].re);
    for (j = 1; j <= 4; j++) {
        ssmlp_section_coefficients(&env, &mid, 0.5 * j, 0, &c, NULL, NULL);
        printf("omega %d a33 %a b33 %a a22 %a b22 %a a44 %a b44 %a a24 %a\n", j, c.a33, c.b33, c.a22,
               c.b22, c.a44, c.b44, c.a24);
    }
    ssmlp_hull_box(177.15 * SSMLP_FOOT_M, 59.06 * SSMLP_FOOT_M, 13.153 * SSMLP_FOOT_M, 41, &hull, NULL);
    ssmlp_loading_displacement(&hull, &env, 8.98 * SSMLP_FOOT_M, 8.98 * SSMLP_FOOT_M, 1, 6.58 * SSMLP_FOOT_M, gyr, &loading, NULL);
    g.scenario = SSMLP_GROUNDING_PINNACLE;
    g.observation = SSMLP_OBSERVED_DEPTHS;
    g.x1_m = 83.5 * SSMLP_FOOT_M;
    g.contact_length_m = 10.0 * SSMLP_FOOT_M;
    g.depth1_m = 6.48 * SSMLP_FOOT_M;
    if (ssmlp_ground_equilibrium(&hull, &loading, &env, &g, &eq, NULL) != SSMLP_STATUS_OK) return 1;
    printf("reaction %a drafts %a %a iterations %u\n", eq.reaction_n, eq.hydro.draft_aft_m,
           eq.hydro.draft_fwd_m, (unsigned)eq.iterations);
    ssmlp_still_water_loads(&hull, &loading, &env, &eq, shear, moment, SSMLP_MAX_STATIONS, &n, NULL, NULL);
    for (i = 0; i < n; i += 8) printf("moment %u %a\n", (unsigned)i, moment[i]);
    return 0;
}
