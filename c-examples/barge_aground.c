/*
 * The paper's box barge (177.15 ft x 59.06 ft x 13.153 ft; weight = its free-floating
 * displacement at 8.98 ft level, spread uniformly) grounded at the bow on a 10 ft shelf. For
 * each of the paper's Table 2 draft pairs: the ground reaction (lost buoyancy) and its centre,
 * then the still-water bending moment at midships and its maximum.
 *
 * Then the barge in waves (paper Figures 5 and 11): Table 2 row 3 on the shelf penetrated
 * 1 ft into clay, stern seas (waves from astern, travelling forward: heading 0 here, the
 * paper's 180 deg R). The heave RAO table (at the centre of gravity and at R), and the
 * vertical bending moment in irregular seas versus Hs: the one-parameter Bretschneider sea,
 * the most probable maximum in 3 h, still water + wave on the sagging side, the largest
 * along the ship; and the Hs at which it reaches the rule design value.
 */
#include <math.h>
#include <stdio.h>
#include "ssmlp.h"

#define FT SSMLP_FOOT_M
#define LT SSMLP_LONG_TON_FORCE_N
#define LTFT SSMLP_LONG_TON_FOOT_NM

static SsmlpHull hull;       /* about 33 kB: static, not on the stack */
static SsmlpLoading loading;

#define N_OMEGA 79
static SsmlpWaveWorkspace ws; /* about 400 kB, initialised once */
static SsmlpHydrodynamics hydro[N_OMEGA];
static SsmlpResponse resp[N_OMEGA];
static SsmlpSectionalLoads loads[N_OMEGA];
/* The record of a recorded sweep (41 stations x 79 frequencies x 1 heading): the loads then
   need no second solve of every section. */
#define N_RECORD (41 * N_OMEGA)
static SsmlpStripRecord strips[N_RECORD];
static SsmlpStationForce forces[N_RECORD];
static SsmlpHydrodynamics hydro_rec[N_OMEGA];
static SsmlpSectionalLoads loads_rec[N_OMEGA];

/* The barge in waves; returns 0 on success. */
static int waves(const SsmlpEnvironment *env, SsmlpGrounding g) {
    static const double paper[7] = {-2514, -4514, -8384, -16722, -28520, -41141, -54031};
    SsmlpEquilibrium eq;
    SsmlpCondition cond;
    SsmlpSoil clay;
    SsmlpDiagnostics diag;
    SsmlpRuleBending rule;
    double omegas[N_OMEGA], heading = 0.0, still[SSMLP_MAX_STATIONS], shear[SSMLP_MAX_STATIONS];
    double rao[N_OMEGA];
    size_t n = 0, i, k, ns = 0;
    int hs_ft;
    int32_t st;

    for (i = 0; i < N_OMEGA; i++) omegas[i] = 0.1 + 0.05 * (double)i;
    /* One grid for the strips, the motions and the loads; the loads take the whole sweep. */
    SsmlpWaveGrid grid = {.omegas_rad_s = omegas, .n_omegas = N_OMEGA, .headings_rad = &heading, .n_headings = 1};
    SsmlpWaveSweep sweep = {0};
    g.scenario = SSMLP_GROUNDING_PENETRABLE;
    g.embedment_m = 1.0 * FT;
    g.draft_fwd_m = 5.70 * FT;
    g.draft_aft_m = 10.60 * FT;
    st = ssmlp_ground_equilibrium(&hull, &loading, env, &g, &eq, &diag);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "equilibrium: %s\n", ssmlp_status_str(st)); return 1; }
    ssmlp_soil_preset(SSMLP_SOIL_CLAY, &clay, NULL);
    st = ssmlp_condition_grounded(&hull, &loading, env, &eq, &clay, &cond, &diag);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "condition: %s\n", ssmlp_status_str(st)); return 1; }
    cond.sections = SSMLP_SECTIONS_LEWIS; /* the paper's method, as its tables */
    st = ssmlp_wave_workspace_init(SSMLP_ABI_VERSION_MAJOR, sizeof ws, &ws, NULL);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "workspace: %s\n", ssmlp_status_str(st)); return 1; }
    st = ssmlp_wave_hydrodynamics(&hull, &cond, &grid, &ws, hydro, N_OMEGA, &n, NULL, &diag);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "hydrodynamics: %s\n", ssmlp_status_str(st)); return 1; }
    st = ssmlp_wave_responses(&hull, &cond, &grid, hydro, resp, N_OMEGA, &n, &diag);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "responses: %s\n", ssmlp_status_str(st)); return 1; }
    for (i = 0; i < N_OMEGA; i++) {
        SsmlpComplex gm[6];
        ssmlp_wave_motion_at(&hull, &cond, &resp[i], cond.body.cog_x_m, 0.0, cond.body.cog_z_m, gm, NULL);
        printf("heave omega=%.2f rao_cog=%.6e rao_r=%.6e contact_force_kn_per_m=%.6e\n", omegas[i],
               hypot(gm[2].re, gm[2].im), hypot(resp[i].motion[2].re, resp[i].motion[2].im),
               hypot(resp[i].contact_force[0][2].re, resp[i].contact_force[0][2].im) / 1e3);
    }
    /* Moments about the axis on the free-floating waterline (8.98 ft above the keel). */
    sweep.grid = grid;
    sweep.hydro = hydro;
    sweep.responses = resp; /* no record: the sections are solved again in ws */
    st = ssmlp_wave_loads(&hull, &loading, &cond, &sweep, 8.98 * FT, &ws, loads, N_OMEGA, &n, &diag);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "wave loads: %s\n", ssmlp_status_str(st)); return 1; }
    {
        /* The same loads from a recorded sweep: equal to the re-solving path's (same arithmetic). */
        size_t ls = 0, lf = 0;
        double worst = 0.0, peak = 0.0;
        st = ssmlp_wave_record_lengths(hull.n_stations, N_OMEGA, 1, &ls, &lf, NULL);
        if (st != SSMLP_STATUS_OK || ls > N_RECORD || lf > N_RECORD) { fprintf(stderr, "record lengths\n"); return 1; }
        SsmlpWaveRecord record = {strips, N_RECORD, forces, N_RECORD};
        st = ssmlp_wave_hydrodynamics(&hull, &cond, &grid, &ws, hydro_rec, N_OMEGA, &n, &record, &diag);
        if (st != SSMLP_STATUS_OK) { fprintf(stderr, "recorded hydrodynamics: %s\n", ssmlp_status_str(st)); return 1; }
        record.n_strips = ls; /* the record's lengths, exactly */
        record.n_forces = lf;
        sweep.hydro = hydro_rec;
        sweep.record = record;
        st = ssmlp_wave_loads(&hull, &loading, &cond, &sweep, 8.98 * FT, NULL, loads_rec, N_OMEGA, &n, &diag);
        if (st != SSMLP_STATUS_OK) { fprintf(stderr, "recorded loads: %s\n", ssmlp_status_str(st)); return 1; }
        for (i = 0; i < N_OMEGA; i++)
            for (k = 0; k < loads[i].n_stations; k++) {
                double a = hypot(loads[i].vertical_moment[k].re, loads[i].vertical_moment[k].im);
                double d = hypot(loads[i].vertical_moment[k].re - loads_rec[i].vertical_moment[k].re,
                                 loads[i].vertical_moment[k].im - loads_rec[i].vertical_moment[k].im);
                if (a > peak) peak = a;
                if (d > worst) worst = d;
            }
        printf("loads recorded strips=%zu forces=%zu max_moment_difference_relative=%.1e\n", ls, lf,
               peak > 0.0 ? worst / peak : worst);
    }
    st = ssmlp_still_water_loads(&hull, &loading, env, &eq, shear, still, SSMLP_MAX_STATIONS, &ns, NULL, NULL);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "still water: %s\n", ssmlp_status_str(st)); return 1; }
    {
        double worst = 0.0;
        for (i = 0; i < N_OMEGA; i++)
            for (k = 0; k < 5; k++)
                if (loads[i].closure[k] > worst) worst = loads[i].closure[k];
        printf("loads closure_worst=%.1e\n", worst);
    }
    ssmlp_rule_bending(177.15 * FT, 59.06 * FT, 1.0, &rule, NULL);
    for (hs_ft = 1; hs_ft <= 7; hs_ft++) {
        SsmlpSpectrum sea = {SSMLP_SPECTRUM_ONE_PARAMETER, 0, 0.0, 0.0, 0.0, 0.0};
        double best = 0.0, at = 0.0;
        sea.hs_m = hs_ft * FT;
        for (k = 0; k < ns; k++) {
            SsmlpStatistics s;
            double total;
            for (i = 0; i < N_OMEGA; i++)
                rao[i] = hypot(loads[i].vertical_moment[k].re, loads[i].vertical_moment[k].im);
            st = ssmlp_response_statistics(omegas, rao, N_OMEGA, &sea, NULL, NULL, 0, env->gravity_m_s2,
                                           3.0 * 3600.0, &s, &diag);
            if (st != SSMLP_STATUS_OK) { fprintf(stderr, "statistics: %s\n", ssmlp_status_str(st)); return 1; }
            total = still[k] - s.most_probable_maximum; /* sagging side */
            if (fabs(total) > fabs(best)) { best = total; at = hull.x_m[k]; }
        }
        printf("bm_hs hs_ft=%d max_bm_lt_ft=%.1f at_ft=%.2f paper_lt_ft=%.0f\n", hs_ft, best / LTFT, at / FT,
               paper[hs_ft - 1]);
    }
    {
        SsmlpSpectrum sea = {SSMLP_SPECTRUM_ONE_PARAMETER, 0, 1.0, 0.0, 0.0, 0.0};
        double best = 1e9, at = 0.0;
        for (k = 0; k < ns; k++) {
            double hs = 0.0;
            uint32_t found = 0;
            for (i = 0; i < N_OMEGA; i++)
                rao[i] = hypot(loads[i].vertical_moment[k].re, loads[i].vertical_moment[k].im);
            st = ssmlp_hs_at_design(omegas, rao, N_OMEGA, &sea, env->gravity_m_s2, 3.0 * 3600.0,
                                    SSMLP_STATISTIC_MOST_PROBABLE_MAX, still[k], rule.wave_sag_nm, 20.0, &hs,
                                    &found, &diag);
            if (st != SSMLP_STATUS_OK) { fprintf(stderr, "crossing: %s\n", ssmlp_status_str(st)); return 1; }
            if (found && hs < best) { best = hs; at = hull.x_m[k]; }
        }
        printf("design design_lt_ft=%.0f crossing_hs_ft=%.2f at_ft=%.2f paper_hs_ft=4-5\n",
               rule.wave_sag_nm / LTFT, best / FT, at / FT);
    }
    return 0;
}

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

    ssmlp_environment_default(&env, NULL);
    st = ssmlp_hull_box(177.15 * FT, 59.06 * FT, 13.153 * FT, 41, &hull, NULL);
    if (st != SSMLP_STATUS_OK) { fprintf(stderr, "hull: %s\n", ssmlp_status_str(st)); return 1; }
    gyr[0] = 0.35 * 59.06 * FT;
    /* Pitch and yaw radii of the uniform mass itself (L / sqrt 12), so that the rigid body and
     * the sectional loads in waves agree (their closure). */
    gyr[1] = 177.15 * FT / sqrt(12.0);
    gyr[2] = gyr[1];
    st = ssmlp_loading_displacement(&hull, &env, 8.98 * FT, 8.98 * FT, 1, 6.58 * FT, gyr, &loading, NULL);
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
        st = ssmlp_lost_buoyancy(&hull, &loading, &env, g.draft_aft_m, g.draft_fwd_m, &r_lost, &x_lost, NULL);
        if (st != SSMLP_STATUS_OK) { fprintf(stderr, "lost buoyancy: %s\n", ssmlp_status_str(st)); return 1; }
        st = ssmlp_ground_equilibrium(&hull, &loading, &env, &g, &eq, &diag);
        printf("row=%d reaction_lt=%.2f centre_ft=%.2f status=%s\n", row, r_lost / LT, x_lost / FT,
               ssmlp_status_name(st));
        if (st != SSMLP_STATUS_OK) continue;
        st = ssmlp_still_water_loads(&hull, &loading, &env, &eq, shear, moment, SSMLP_MAX_STATIONS,
                                     &n, closure,
                                     NULL);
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
        st = ssmlp_rule_bending(177.15 * FT, 59.06 * FT, 1.0, &rb, NULL);
        printf("rule status=%d wave_sag_lt_ft=%.1f wave_hog_lt_ft=%.1f length_out_of_range=%d\n", (int)st,
               rb.wave_sag_lt_ft, rb.wave_hog_lt_ft, (rb.flags & SSMLP_RULE_FLAG_LENGTH_OUT_OF_RANGE) != 0);
    }
    return waves(&env, g);
}
