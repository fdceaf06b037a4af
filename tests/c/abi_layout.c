/*
 * ABI layout as the C compiler sees it (sizes and offsets, checked against Rust's by
 * tests/abi_layout.rs), and a 6x6 complex solve through ssmlp_lu6_solve with a known answer.
 */
#include <stddef.h>
#include <stdio.h>
#include "ssmlp.h"

#define SIZE(T) printf("type=" #T " size=%u\n", (unsigned)sizeof(T))
#define OFFSET(T, f) printf("type=" #T " field=" #f " offset=%u\n", (unsigned)offsetof(T, f))

int main(void) {
    SsmlpMat6 a;
    SsmlpComplex b[6], x[6];
    int i, j;
    int32_t st;
    double max_err = 0.0;

    SIZE(SsmlpComplex);
    SIZE(SsmlpMat6);
    SIZE(SsmlpSoil);
    SIZE(SsmlpContactPatch);
    SIZE(SsmlpDiagnostics);
    OFFSET(SsmlpComplex, im);
    OFFSET(SsmlpSoil, poisson_ratio);
    OFFSET(SsmlpSoil, density_kg_m3);
    OFFSET(SsmlpSoil, hysteretic_damping);
    OFFSET(SsmlpContactPatch, embedment_m);
    OFFSET(SsmlpContactPatch, z_m);
    OFFSET(SsmlpDiagnostics, arg_index);
    OFFSET(SsmlpDiagnostics, index);
    OFFSET(SsmlpDiagnostics, value);
    printf("sizeof_status=%u abi_version=%u\n", (unsigned)sizeof(SsmlpStatus),
           (unsigned)ssmlp_abi_version());

    /* A complex symmetric, diagonally dominant system with x_k = (k+1) - i k / 2 known. */
    for (i = 0; i < 6; i++) {
        for (j = 0; j < 6; j++) {
            a.m[i][j].re = (i == j) ? 10.0 + i : 1.0 / (1.0 + i + j);
            a.m[i][j].im = (i == j) ? 0.5 * i : 0.1 * (i + j);
        }
    }
    for (i = 0; i < 6; i++) {
        b[i].re = 0.0;
        b[i].im = 0.0;
        for (j = 0; j < 6; j++) {
            double xr = j + 1.0, xi = -0.5 * j;
            b[i].re += a.m[i][j].re * xr - a.m[i][j].im * xi;
            b[i].im += a.m[i][j].re * xi + a.m[i][j].im * xr;
        }
    }
    st = ssmlp_lu6_solve(&a, b, 1, x, NULL, NULL);
    for (i = 0; i < 6; i++) {
        double er = x[i].re - (i + 1.0), ei = x[i].im + 0.5 * i;
        double e = er * er + ei * ei;
        if (e > max_err) max_err = e;
    }
    printf("lu6 status=%d max_error_sq=%.3e\n", (int)st, max_err);

    /* A singular matrix: status SINGULAR, x untouched. */
    for (i = 0; i < 6; i++) a.m[5][i] = a.m[4][i];
    x[0].re = 12345.0;
    {
        SsmlpDiagnostics d;
        st = ssmlp_lu6_solve(&a, b, 1, x, NULL, &d);
        printf("singular status=%d pivot_column=%u untouched=%d message=\"%s\"\n", (int)st,
               (unsigned)d.index, x[0].re == 12345.0, ssmlp_status_str(st));
    }
    printf("null status=%d unknown=\"%s\"\n", (int)ssmlp_lu6_solve(NULL, b, 1, x, NULL, NULL),
           ssmlp_status_str(424242));
    return 0;
}
