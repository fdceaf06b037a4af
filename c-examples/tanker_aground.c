/*
 * The paper's Series 60 tanker (Table 3, Figure 12) through the C ABI. No offsets are at
 * hand, so the documented parametric form of ssmlp_hull_ship_form stands in: L 190.5 m,
 * B 29.26 m, D 15.24 m, T 10.36 m, Cb 0.8316 (49230 t), Cm 0.995, Cw 0.84 (the paper's 0.81
 * cannot go with Cb 0.83 on a wall-sided hull). Mass in proportion to the buoyancy, KG = 0.6 D,
 * roll radius 0.35 B, pitch and yaw radii of the mass distribution itself.
 *
 * Bow aground on clay over 19.05 m x 29.26 m, the centre 9.525 m from the FP, the keel
 * pinned 1 m (and 2 m) above its free-floating depth there. Prints the reactions, the
 * beam-seas heave (at G) for embedments 0-3 m, and in following seas (waves from astern: the
 * paper's 180 deg R, heading 0 here) the largest still water + wave sagging moment versus Hs
 * (one-parameter Bretschneider, most probable maximum in 3 h) and the Hs at which it reaches
 * the IACS design value (still water + wave sagging).
 */
#include <math.h>
#include <stdio.h>
#include "ssmlp.h"

#define N_OMEGA 60
#define N_HEADING 2

static SsmlpHull hull;
static SsmlpLoading loading;
static SsmlpWaveWorkspace ws;
static SsmlpHydrodynamics hydro[N_OMEGA * N_HEADING];
static SsmlpResponse resp[N_OMEGA * N_HEADING];
static SsmlpSectionalLoads loads[N_OMEGA * N_HEADING];

static double amp(const SsmlpComplex *z) { return hypot(z->re, z->im); }

#define CHECK(what)                                                                   \
    if (st != SSMLP_STATUS_OK) {                                                      \
        fprintf(stderr, "%s: %s (arg %u)\n", what, ssmlp_status_str(st), diag.arg_index); \
        return 1;                                                                     \
    }

int main(void) {
    static const char *paper[5] = {"-54.1", "-418.6", "-1373", "-3167", "-"};
    const double pi = 3.14159265358979323846;
    const double L = 190.5, B = 29.26, D = 15.24, T = 10.36;
    SsmlpEnvironment env;
    SsmlpGrounding g;
    SsmlpEquilibrium eq;
    SsmlpCondition cond;
    SsmlpSoil clay;
    SsmlpDiagnostics diag;
    SsmlpRuleBending rule;
    double omegas[N_OMEGA], headings[N_HEADING] = {0.0, 0.5 * pi}, gyr[3];
    double still[SSMLP_MAX_STATIONS], shear[SSMLP_MAX_STATIONS], rao[N_OMEGA];
    double ta, tf, m = 0.0, mx = 0.0, mxx = 0.0, design;
    size_t n = 0, i, k, ns = 0;
    int rise, hs, e;
    int32_t st;

    for (i = 0; i < N_OMEGA; i++) omegas[i] = 0.1 + 0.05 * (double)i;
    SsmlpWaveGrid grid = {.omegas_rad_s = omegas, .n_omegas = N_OMEGA, .headings_rad = headings, .n_headings = N_HEADING};
    ssmlp_environment_default(&env, NULL);
    st = ssmlp_hull_ship_form(L, B, D, T, 0.8316, 0.84, 0.995, 41, &hull, NULL);
    CHECK("hull");
    gyr[0] = 0.35 * B;
    gyr[1] = gyr[2] = 1.0;
    st = ssmlp_loading_displacement(&hull, &env, T, T, 0, 0.6 * D, gyr, &loading, NULL);
    CHECK("loading");
    /* Pitch and yaw radii of the distribution (mass constant per interval: exact sums). */
    for (i = 0; i + 1 < hull.n_stations; i++) {
        double h = hull.x_m[i + 1] - hull.x_m[i], c = 0.5 * (hull.x_m[i + 1] + hull.x_m[i]);
        double w = loading.mass_per_length_kg_m[i] * h;
        m += w;
        mx += w * c;
        mxx += w * (c * c + h * h / 12.0);
    }
    loading.gyradius_pitch_m = loading.gyradius_yaw_m = sqrt(mxx / m - (mx / m) * (mx / m));
    st = ssmlp_free_floating(&hull, &loading, &env, &ta, &tf, NULL);
    CHECK("free floating");

    g.scenario = SSMLP_GROUNDING_PINNACLE;
    g.observation = SSMLP_OBSERVED_DEPTHS;
    g.x1_m = 0.5 * L - 9.525;
    g.x2_m = 0.0;
    g.contact_length_m = 19.05;
    g.contact_breadth_m = B;
    g.embedment_m = 0.0;
    g.draft_aft_m = g.draft_fwd_m = 0.0;
    g.depth2_m = 0.0;
    for (rise = 2; rise >= 1; rise--) {
        /* The keel at the contact raised `rise` metres above its free-floating depth. */
        g.depth1_m = ta + (tf - ta) * (g.x1_m - hull.x_ap_m) / (hull.x_fp_m - hull.x_ap_m) - rise;
        st = ssmlp_ground_equilibrium(&hull, &loading, &env, &g, &eq, &diag);
        CHECK("equilibrium");
        printf("reaction rise_m=%d reaction_kn=%.1f centre_m=%.3f paper_kn=%s\n", rise, eq.reaction_n / 1e3,
               eq.reaction_x_m, rise == 1 ? "11449" : "22867");
    }
    ssmlp_soil_preset(SSMLP_SOIL_CLAY, &clay, NULL);
    st = ssmlp_wave_workspace_init(SSMLP_ABI_VERSION_MAJOR, sizeof ws, &ws, NULL);
    CHECK("workspace");
    /* Hydrodynamics once (hull, drafts and R do not change with the embedment). */
    st = ssmlp_condition_grounded(&hull, &loading, &env, &eq, &clay, &cond, &diag);
    CHECK("condition");
    cond.sections = SSMLP_SECTIONS_LEWIS; /* the paper's method, as its tables */
    st = ssmlp_wave_hydrodynamics(&hull, &cond, &grid, &ws, hydro, N_OMEGA * N_HEADING, &n, NULL, &diag);
    CHECK("hydrodynamics");
    for (e = 3; e >= 0; e--) {
        SsmlpEquilibrium eq_e = eq;
        double peak = 0.0, at = 0.0, mean = 0.0;
        eq_e.patch_embedment_m = (double)e;
        st = ssmlp_condition_grounded(&hull, &loading, &env, &eq_e, &clay, &cond, &diag);
        CHECK("condition");
        cond.sections = SSMLP_SECTIONS_LEWIS; /* the paper's method, as its tables */
        st = ssmlp_wave_responses(&hull, &cond, &grid, hydro, resp, N_OMEGA * N_HEADING, &n, &diag);
        CHECK("responses");
        for (i = 0; i < N_OMEGA; i++) {
            SsmlpComplex gm[6];
            double h;
            ssmlp_wave_motion_at(&hull, &cond, &resp[i * N_HEADING + 1], cond.body.cog_x_m, 0.0,
                                 cond.body.cog_z_m, gm,
                                 NULL);
            h = amp(&gm[2]);
            mean += h / N_OMEGA;
            if (omegas[i] >= 0.5 && h > peak) { peak = h; at = omegas[i]; }
        }
        printf("heave embedment_m=%d peak=%.6e at=%.2f mean=%.6e\n", e, peak, at, mean);
    }
    /* Loop ended at 0 m; redo the responses at 1 m for the loads. */
    eq.patch_embedment_m = 1.0;
    st = ssmlp_condition_grounded(&hull, &loading, &env, &eq, &clay, &cond, &diag);
    CHECK("condition");
    cond.sections = SSMLP_SECTIONS_LEWIS; /* the paper's method, as its tables */
    st = ssmlp_wave_responses(&hull, &cond, &grid, hydro, resp, N_OMEGA * N_HEADING, &n, &diag);
    CHECK("responses");
    {
        SsmlpWaveSweep sweep = {.grid = grid, .hydro = hydro, .responses = resp};
        st = ssmlp_wave_loads(&hull, &loading, &cond, &sweep, T, &ws, loads, N_OMEGA * N_HEADING, &n, &diag);
    }
    CHECK("wave loads");
    st = ssmlp_still_water_loads(&hull, &loading, &env, &eq, shear, still, SSMLP_MAX_STATIONS, &ns, NULL, NULL);
    CHECK("still water");
    ssmlp_rule_bending(L, B, 0.83, &rule, NULL);
    design = rule.wave_sag_nm + rule.still_water_sag_nm;
    for (hs = 1; hs <= 5; hs++) {
        SsmlpSpectrum sea = {SSMLP_SPECTRUM_ONE_PARAMETER, 0, 0.0, 0.0, 0.0, 0.0};
        double best = 0.0, at = 0.0;
        sea.hs_m = hs;
        for (k = 0; k < ns; k++) {
            SsmlpStatistics s;
            double total;
            for (i = 0; i < N_OMEGA; i++) rao[i] = amp(&loads[i * N_HEADING].vertical_moment[k]);
            st = ssmlp_response_statistics(omegas, rao, N_OMEGA, &sea, NULL, NULL, 0, env.gravity_m_s2,
                                           3.0 * 3600.0, &s, &diag);
            CHECK("statistics");
            total = still[k] - s.most_probable_maximum;
            if (fabs(total) > fabs(best)) { best = total; at = hull.x_m[k]; }
        }
        printf("bm_hs hs_m=%d max_bm_mnm=%.2f at_m=%.2f paper_mnm=%s\n", hs, best / 1e6, at, paper[hs - 1]);
    }
    {
        SsmlpSpectrum sea = {SSMLP_SPECTRUM_ONE_PARAMETER, 0, 1.0, 0.0, 0.0, 0.0};
        double best = 1e9, at = 0.0;
        for (k = 0; k < ns; k++) {
            double h = 0.0;
            uint32_t found = 0;
            for (i = 0; i < N_OMEGA; i++) rao[i] = amp(&loads[i * N_HEADING].vertical_moment[k]);
            st = ssmlp_hs_at_design(omegas, rao, N_OMEGA, &sea, env.gravity_m_s2, 3.0 * 3600.0,
                                    SSMLP_STATISTIC_MOST_PROBABLE_MAX, still[k], design, 30.0, &h, &found, &diag);
            CHECK("crossing");
            if (found && h < best) { best = h; at = hull.x_m[k]; }
        }
        printf("design design_mnm=%.1f crossing_hs_m=%.3f at_m=%.2f paper_hs_m=3-4\n", design / 1e6, best, at);
    }
    return 0;
}
