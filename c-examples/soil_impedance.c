/*
 * The paper's box barge grounded in clay: soil impedance of the 10 ft x 59.06 ft contact
 * patch with 1 ft embedment (soil.md section 11), at the centre of the contact base and
 * at the centre of gravity, in the paper's units (kip, ft, rad) and in SI.
 *
 * The centre of gravity is taken at midships, KG = 6.58 ft (half the 13.153 ft depth, an
 * assumption: the paper gives no KG); the base centre is 83.5 ft forward of it at the keel.
 */
#include <stdio.h>
#include "ssmlp.h"

#define FT_M SSMLP_FOOT_M
#define KIP_N SSMLP_KIP_N

/* Conversion from SI to kip/ft (translation), kip (coupling) or kip*ft/rad (rotation). */
static double to_paper(int j, int k, double si, const char **unit) {
    int jr = j >= 3, kr = k >= 3;
    if (!jr && !kr) { *unit = "kip/ft"; return si * FT_M / KIP_N; }
    if (jr && kr) { *unit = "kip*ft/rad"; return si / (KIP_N * FT_M); }
    *unit = "kip/rad"; return si / KIP_N;
}

static const char *si_unit(int j, int k) {
    int jr = j >= 3, kr = k >= 3;
    if (!jr && !kr) return "N/m";
    if (jr && kr) return "N*m/rad";
    return "N/rad";
}

static void print_matrix(const char *point, double omega, const SsmlpMat6 *m) {
    /* The diagonal, the embedment couplings and the lever-arm couplings of the transfer. */
    static const int terms[][2] = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5},
                                   {0, 4}, {1, 3}, {2, 4}, {1, 5}, {3, 5}};
    size_t t;
    for (t = 0; t < sizeof terms / sizeof terms[0]; t++) {
        int j = terms[t][0], k = terms[t][1];
        const char *unit;
        double re = to_paper(j, k, m->m[j][k].re, &unit);
        double im = to_paper(j, k, m->m[j][k].im, &unit);
        printf("point=%s omega_rad_s=%.2f term=K%d%d re=%.6e im=%.6e unit=%s si_re=%.6e si_im=%.6e si_unit=%s\n",
               point, omega, j + 1, k + 1, re, im, unit, m->m[j][k].re, m->m[j][k].im,
               si_unit(j, k));
    }
}

int main(void) {
    SsmlpSoil clay;
    SsmlpContactPatch patch;
    SsmlpMat6 at_cog, at_base;
    SsmlpDiagnostics diag;
    uint32_t flags = 0;
    double omegas[2] = {0.0, 1.0};
    int i;
    int32_t st;

    printf("ssmlp_abi_version=%u.%u header=%d.%d\n", (unsigned)(ssmlp_abi_version() >> 16),
           (unsigned)(ssmlp_abi_version() & 0xffffu), SSMLP_ABI_VERSION_MAJOR,
           SSMLP_ABI_VERSION_MINOR);
    st = ssmlp_soil_preset(SSMLP_SOIL_CLAY, &clay, NULL);
    if (st != SSMLP_STATUS_OK) {
        fprintf(stderr, "preset: %s\n", ssmlp_status_str(st));
        return 1;
    }
    printf("soil=clay shear_modulus_pa=%.6e poisson_ratio=%.3f density_kg_m3=%.6e\n",
           clay.shear_modulus_pa, clay.poisson_ratio, clay.density_kg_m3);

    patch.length_m = 10.0 * FT_M;
    patch.breadth_m = 59.06 * FT_M;
    patch.embedment_m = 1.0 * FT_M;
    patch.x_m = 83.5 * FT_M;
    patch.y_m = 0.0;
    patch.z_m = -6.58 * FT_M;

    for (i = 0; i < 2; i++) {
        st = ssmlp_soil_impedance(&clay, &patch, omegas[i], &at_cog, &at_base, &flags, &diag);
        if (st != SSMLP_STATUS_OK) {
            fprintf(stderr, "impedance: %s (argument %u)\n", ssmlp_status_str(st),
                    (unsigned)diag.arg_index);
            return 1;
        }
        printf("flags=%u aspect_extrapolated=%d psi_capped=%d\n", (unsigned)flags,
               (flags & SSMLP_SOIL_FLAG_ASPECT) != 0, (flags & SSMLP_SOIL_FLAG_PSI_CAPPED) != 0);
        print_matrix("base", omegas[i], &at_base);
        print_matrix("cog", omegas[i], &at_cog);
    }

    /* The plain entry point gives the same matrix about the reference point. */
    {
        SsmlpMat6 plain;
        st = ssmlp_soil_impedance(&clay, &patch, 1.0, &plain, NULL, NULL, NULL);
        printf("plain_status=%d plain_equals_ex=%d\n", (int)st,
               plain.m[4][4].re == at_cog.m[4][4].re && plain.m[2][2].im == at_cog.m[2][2].im);
    }

    /* Bad input: an incompressible soil is refused with a status naming the field. */
    clay.poisson_ratio = 0.5;
    st = ssmlp_soil_impedance(&clay, &patch, 1.0, &at_cog, NULL, NULL, &diag);
    printf("bad_input status=%d arg_index=%u value=%.3f message=\"%s\"\n", (int)st,
           (unsigned)diag.arg_index, diag.value, ssmlp_status_str(st));
    return 0;
}
