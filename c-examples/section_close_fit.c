/*
 * The paper barge's midsection as its own offsets (a box, B 18.0015 m x T 2.7371 m) solved
 * by the close-fit method: 2-D added mass and damping per unit length over 0.2 to 3.0 rad/s,
 * sea water, in the depth given as argv[1] in metres (absent: deep water). SI, ship axes,
 * roll about the waterline point.
 *
 *   section_close_fit          deep water
 *   section_close_fit 3.2845   h/T = 1.2
 */
#include <stdio.h>
#include <stdlib.h>
#include "ssmlp.h"

/* About 2.2 MB: static storage, never the stack. */
static SsmlpSectionWorkspace ws;

int main(int argc, char **argv) {
    SsmlpEnvironment env;
    SsmlpSectionOffsets box = {
        .draft_m = 2.7371,
        .n_points = 3,
        .y_m = {0.0, 18.0015 / 2.0, 18.0015 / 2.0}, /* keel centre, bilge, waterline */
        .z_m = {0.0, 0.0, 2.7371},
    };
    SsmlpSectionCoefficients c;
    SsmlpDiagnostics diag;
    int i;

    if (ssmlp_environment_default(&env, NULL) != SSMLP_STATUS_OK) return 1;
    if (argc > 1) env.water_depth_m = strtod(argv[1], NULL);
    if (ssmlp_section_workspace_init(SSMLP_ABI_VERSION_MAJOR, sizeof ws, &ws, &diag) !=
        SSMLP_STATUS_OK) {
        fprintf(stderr, "workspace: %s\n", ssmlp_status_str(diag.status));
        return 1;
    }
    for (i = 2; i <= 30; i++) {
        double omega = 0.1 * i;
        int32_t st = ssmlp_section_close_fit(&env, &box, omega, &ws, &c, &diag);
        if (st != SSMLP_STATUS_OK) {
            fprintf(stderr, "omega %.1f: %s (argument %u, value %g)\n", omega,
                    ssmlp_status_str(st), (unsigned)diag.arg_index, diag.value);
            return 1;
        }
        printf("omega=%.1f a22=%.6e b22=%.6e a33=%.6e b33=%.6e a44=%.6e b44=%.6e a24=%.6e "
               "b24=%.6e\n",
               omega, c.a22, c.b22, c.a33, c.b33, c.a44, c.b44, c.a24, c.b24);
    }
    return 0;
}
