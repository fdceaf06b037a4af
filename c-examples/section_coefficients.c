/*
 * The paper barge's midsection (B = 59.06 ft, T = 8.98 ft, rectangular: area = B T) as a
 * Lewis form: 2-D added mass and damping per unit length over 0.2 to 4 rad/s, deep sea
 * water, default multipoles. SI, ship axes, roll about the waterline point.
 */
#include <stdio.h>
#include "ssmlp.h"

int main(void) {
    SsmlpEnvironment env;
    SsmlpSectionShape mid;
    SsmlpSectionCoefficients c;
    SsmlpSectionChecks checks;
    SsmlpDiagnostics diag;
    int i;
    int32_t st;

    if (ssmlp_environment_default(&env, NULL) != SSMLP_STATUS_OK) return 1;
    mid.beam_m = 59.06 * SSMLP_FOOT_M;
    mid.draft_m = 8.98 * SSMLP_FOOT_M;
    mid.area_m2 = mid.beam_m * mid.draft_m;
    printf("section beam_m=%.6f draft_m=%.6f area_m2=%.6f rho=%.1f g=%.5f\n", mid.beam_m,
           mid.draft_m, mid.area_m2, env.water_density_kg_m3, env.gravity_m_s2);
    for (i = 1; i <= 20; i++) {
        double omega = 0.2 * i;
        st = ssmlp_section_coefficients(&env, &mid, omega, 0, &c, &checks, &diag);
        if (st != SSMLP_STATUS_OK) {
            fprintf(stderr, "omega %.2f: %s\n", omega, ssmlp_status_str(st));
            return 1;
        }
        printf("omega_rad_s=%.2f xi=%.9e a33=%.9e b33=%.9e a22=%.9e b22=%.9e a24=%.9e "
               "b24=%.9e a44=%.9e b44=%.9e sigma_used=%.6f flags=%u residual=%.3e "
               "multipoles=%u\n",
               omega, checks.xi, c.a33, c.b33, c.a22, c.b22, c.a24, c.b24, c.a44, c.b44,
               c.sigma_used, (unsigned)c.flags, c.energy_residual, (unsigned)checks.multipoles);
    }
    /* Roll about the centre of gravity, KG = 6.58 ft: G is 2.4 ft below the 8.98 ft
       waterline, so z = KG - T < 0. */
    {
        SsmlpSectionCoefficients at_g;
        double z = (6.58 - 8.98) * SSMLP_FOOT_M;
        ssmlp_section_coefficients(&env, &mid, 1.0, 0, &c, NULL, NULL);
        st = ssmlp_section_transfer_roll(&c, z, &at_g, NULL);
        printf("transfer status=%d z_m=%.6f a44=%.9e a24=%.9e\n", (int)st, z, at_g.a44, at_g.a24);
    }
    /* A dry section and a bad one. */
    mid.draft_m = 0.0;
    mid.area_m2 = 0.0;
    st = ssmlp_section_coefficients(&env, &mid, 1.0, 0, &c, NULL, NULL);
    printf("dry status=%d flags=%u a33=%.1f\n", (int)st, (unsigned)c.flags, c.a33);
    mid.draft_m = -1.0;
    st = ssmlp_section_coefficients(&env, &mid, 1.0, 0, &c, NULL, &diag);
    printf("bad status=%d arg_index=%u value=%.1f message=\"%s\"\n", (int)st,
           (unsigned)diag.arg_index, diag.value, ssmlp_status_str(st));
    return 0;
}
