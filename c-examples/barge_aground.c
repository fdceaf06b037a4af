/*
 * The paper's box barge (177.15 ft x 59.06 ft x 13.153 ft; weight = its free-floating
 * displacement at 8.98 ft level, spread uniformly) grounded at the bow on a 10 ft shelf. For
 * each of the paper's Table 2 draft pairs: the ground reaction (lost buoyancy) and its centre,
 * then the still-water bending moment at midships and its maximum.
 */
#include <stdio.h>
#include "ssmlp.h"

#define FT SSMLP_FOOT_M
#define LT SSMLP_LONG_TON_FORCE_N
#define LTFT SSMLP_LONG_TON_FOOT_NM

static SsmlpHull hull;       /* about 33 kB: static, not on the stack */
static SsmlpLoading loading;

int main(void) {
    SsmlpEnvironment env;
    SsmlpGrounding g;
    SsmlpEquilibrium eq;
    SsmlpDiagnostics diag;
    double shear[SSMLP_MAX_STATIONS], moment[SSMLP_MAX_STATIONS], closure[2];
    double gyr[3];
    size_t n = 0, i;
    /* Table 2: forward and aft drafts, ft. */
    static const double drafts[3][2] = {{8.45, 9.29}, {6.80, 10.06}, {5.70, 10.60}};
    int row;
    int32_t st;

    ssmlp_environment_default(&env);
    st = ssmlp_hull_box(177.15 * FT, 59.06 * FT, 13.153 * FT, 41, &hull);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "hull: %s\n", ssmlp_status_str(st)); return 1; }
    gyr[0] = 0.35 * 59.06 * FT;
    gyr[1] = 0.25 * 177.15 * FT;
    gyr[2] = gyr[1];
    st = ssmlp_loading_displacement(&hull, &env, 8.98 * FT, 8.98 * FT, 1, 6.58 * FT, gyr, &loading);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "loading: %s\n", ssmlp_status_str(st)); return 1; }

    g.scenario = SSMLP_GROUNDING_SHELF;
    g.observation = SSMLP_OBSERVED_DRAFTS;
    g.x1_m = (88.575 - 10.0) * FT;
    g.x2_m = 88.575 * FT;
    g.contact_length_m = 0.0;
    g.contact_breadth_m = 59.055 * FT;
    g.embedment_m = 0.0;
    g.depth1_m = g.depth2_m = 0.0;
    for (row = 1; row <= 3; row++) {
        double r_lost, x_lost;
        g.draft_fwd_m = drafts[row - 1][0] * FT;
        g.draft_aft_m = drafts[row - 1][1] * FT;
        /* The salvor's first sum (lost buoyancy), then the scenario with its contact check. */
        st = ssmlp_lost_buoyancy(&hull, &loading, &env, g.draft_aft_m, g.draft_fwd_m, &r_lost, &x_lost);
        if (st != SSMLP_STATUS_OK) { fprintf(stderr, "lost buoyancy: %s\n", ssmlp_status_str(st)); return 1; }
        st = ssmlp_ground_equilibrium(&hull, &loading, &env, &g, &eq, &diag);
        printf("row=%d reaction_lt=%.2f centre_ft=%.2f status=%s\n", row, r_lost / LT, x_lost / FT,
               ssmlp_status_name(st));
        if (st != SSMLP_STATUS_OK) continue;
        st = ssmlp_still_water_loads(&hull, &loading, &env, &eq, shear, moment, SSMLP_MAX_STATIONS,
                                     &n, closure);
        if (st != SSMLP_STATUS_OK || n != 41) { fprintf(stderr, "loads: %s\n", ssmlp_status_str(st)); return 1; }
        {
            size_t imax = 0;
            for (i = 0; i < n; i++)
                if ((moment[i] < 0 ? -moment[i] : moment[i]) > (moment[imax] < 0 ? -moment[imax] : moment[imax])) imax = i;
            printf("row=%d midships_bm_lt_ft=%.1f max_bm_lt_ft=%.1f max_at_ft=%.2f closure_shear=%.1e closure_moment=%.1e\n",
                   row, moment[n / 2] / LTFT, moment[imax] / LTFT, hull.x_m[imax] / FT, closure[0], closure[1]);
        }
    }
    {
        SsmlpRuleBending rb;
        st = ssmlp_rule_bending(177.15 * FT, 59.06 * FT, 1.0, &rb);
        printf("rule status=%d wave_sag_lt_ft=%.1f wave_hog_lt_ft=%.1f length_out_of_range=%d\n", (int)st,
               rb.wave_sag_lt_ft, rb.wave_hog_lt_ft, (rb.flags & SSMLP_RULE_FLAG_LENGTH_OUT_OF_RANGE) != 0);
    }
    return 0;
}
