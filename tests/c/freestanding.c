/*
 * Freestanding proof (c-abi.md section 2 item 5): no libc at all. Built with
 *   -ffreestanding -fno-builtin -nostdlib -static -Wl,--gc-sections
 * it supplies its own mem* routines, abort and _start (raw Linux syscalls), links the ssmlp
 * static library, runs the soil impedance, a 6x6 complex solve and the full analysis of a
 * grounded barge (hull, loading, equilibrium, still-water loads, then the wave stage: the
 * condition, hydrodynamics, motions and sectional loads), checks them and exits 0.
 */
#include <stddef.h>
#include <stdint.h>
#include "ssmlp.h"

/* ---- the five routines the Rust library may call (plus abort for its panic handler) ---- */
void *memcpy(void *d, const void *s, size_t n) {
    unsigned char *dp = d;
    const unsigned char *sp = s;
    while (n--) *dp++ = *sp++;
    return d;
}
void *memmove(void *d, const void *s, size_t n) {
    unsigned char *dp = d;
    const unsigned char *sp = s;
    if (dp < sp) {
        while (n--) *dp++ = *sp++;
    } else {
        while (n--) dp[n] = sp[n];
    }
    return d;
}
void *memset(void *d, int c, size_t n) {
    unsigned char *dp = d;
    while (n--) *dp++ = (unsigned char)c;
    return d;
}
int memcmp(const void *a, const void *b, size_t n) {
    const unsigned char *x = a, *y = b;
    for (; n; n--, x++, y++)
        if (*x != *y) return *x - *y;
    return 0;
}
int bcmp(const void *a, const void *b, size_t n) { return memcmp(a, b, n); }

/* ---- raw syscalls ---- */
static long sys3(long nr, long a, long b, long c) {
    long ret;
#if defined(__x86_64__)
    __asm__ volatile("syscall" : "=a"(ret) : "a"(nr), "D"(a), "S"(b), "d"(c) : "rcx", "r11", "memory");
#elif defined(__aarch64__)
    register long x8 __asm__("x8") = nr;
    register long x0 __asm__("x0") = a;
    register long x1 __asm__("x1") = b;
    register long x2 __asm__("x2") = c;
    __asm__ volatile("svc 0" : "+r"(x0) : "r"(x8), "r"(x1), "r"(x2) : "memory");
    ret = x0;
#elif defined(__arm__)
    register long r7 __asm__("r7") = nr;
    register long r0 __asm__("r0") = a;
    register long r1 __asm__("r1") = b;
    register long r2 __asm__("r2") = c;
    __asm__ volatile("svc 0" : "+r"(r0) : "r"(r7), "r"(r1), "r"(r2) : "memory");
    ret = r0;
#else
#error "freestanding.c: unsupported architecture"
#endif
    return ret;
}
#if defined(__x86_64__)
#define SYS_WRITE 1
#define SYS_EXIT 60
#elif defined(__aarch64__)
#define SYS_WRITE 64
#define SYS_EXIT 93
#else
#define SYS_WRITE 4
#define SYS_EXIT 1
#endif

static void put(const char *s) {
    size_t n = 0;
    while (s[n]) n++;
    sys3(SYS_WRITE, 1, (long)s, (long)n);
}
static void put_int(long v) {
    char buf[24];
    int i = 23;
    int neg = v < 0;
    unsigned long u = neg ? (unsigned long)(-v) : (unsigned long)v;
    buf[i] = 0;
    do {
        buf[--i] = (char)('0' + u % 10);
        u /= 10;
    } while (u && i > 1);
    if (neg) buf[--i] = '-';
    put(buf + i);
}
static void __attribute__((noreturn)) quit(int code) {
    for (;;) sys3(SYS_EXIT, code, 0, 0);
}
void __attribute__((noreturn)) abort(void) { quit(134); }

static SsmlpHull hull;
static SsmlpLoading loading;
static SsmlpWaveWorkspace ws;

/* The paper's barge aground (Table 2 row 3, clay, 1 ft) in stern seas at 1 rad/s. */
static int analysis(void) {
    const double ft = SSMLP_FOOT_M;
    SsmlpEnvironment env;
    SsmlpGrounding g;
    SsmlpEquilibrium eq;
    SsmlpSoil clay;
    SsmlpCondition cond;
    SsmlpHydrodynamics h;
    SsmlpResponse r;
    SsmlpSectionalLoads l;
    double gyr[3], shear[SSMLP_MAX_STATIONS], moment[SSMLP_MAX_STATIONS], omega = 1.0, mu = 0.0;
    SsmlpWaveGrid grid;
    SsmlpWaveSweep sweep;
    size_t n;
    long heave_micro, bm_kn_m;
    ssmlp_environment_default(&env, NULL);
    if (ssmlp_hull_box(177.15 * ft, 59.06 * ft, 13.153 * ft, 41, &hull, NULL) != SSMLP_STATUS_OK) return 10;
    gyr[0] = 0.35 * 59.06 * ft;
    gyr[1] = gyr[2] = 0.2887 * 177.15 * ft;
    if (ssmlp_loading_displacement(&hull, &env, 8.98 * ft, 8.98 * ft, 1, 6.58 * ft, gyr, &loading, NULL) !=
        SSMLP_STATUS_OK)
        return 11;
    memset(&g, 0, sizeof g);
    g.scenario = SSMLP_GROUNDING_PENETRABLE;
    g.observation = SSMLP_OBSERVED_DRAFTS;
    g.x1_m = 78.575 * ft;
    g.x2_m = 88.575 * ft;
    g.contact_breadth_m = 59.055 * ft;
    g.embedment_m = 1.0 * ft;
    g.draft_aft_m = 10.60 * ft;
    g.draft_fwd_m = 5.70 * ft;
    if (ssmlp_ground_equilibrium(&hull, &loading, &env, &g, &eq, NULL) != SSMLP_STATUS_OK) return 12;
    if (ssmlp_still_water_loads(&hull, &loading, &env, &eq, shear, moment, SSMLP_MAX_STATIONS, &n, NULL, NULL) !=
        SSMLP_STATUS_OK)
        return 13;
    if (ssmlp_soil_preset(SSMLP_SOIL_CLAY, &clay, NULL) != SSMLP_STATUS_OK) return 14;
    if (ssmlp_condition_grounded(&hull, &loading, &env, &eq, &clay, &cond, NULL) != SSMLP_STATUS_OK) return 15;
    if (ssmlp_wave_workspace_init(SSMLP_ABI_VERSION_MAJOR, sizeof ws, &ws, NULL) != SSMLP_STATUS_OK) return 16;
    grid.omegas_rad_s = &omega;
    grid.n_omegas = 1;
    grid.headings_rad = &mu;
    grid.n_headings = 1;
    if (ssmlp_wave_hydrodynamics(&hull, &cond, &grid, &ws, &h, 1, &n, NULL, NULL) != SSMLP_STATUS_OK) return 17;
    if (ssmlp_wave_responses(&hull, &cond, &grid, &h, &r, 1, &n, NULL) != SSMLP_STATUS_OK) return 18;
    memset(&sweep, 0, sizeof sweep);
    sweep.grid = grid;
    sweep.hydro = &h;
    sweep.responses = &r;
    if (ssmlp_wave_loads(&hull, &loading, &cond, &sweep, 8.98 * ft, &ws, &l, 1, &n, NULL) != SSMLP_STATUS_OK)
        return 19;
    heave_micro = (long)((r.motion[2].re * r.motion[2].re + r.motion[2].im * r.motion[2].im) * 1e12);
    bm_kn_m = (long)((l.vertical_moment[20].re * l.vertical_moment[20].re +
                      l.vertical_moment[20].im * l.vertical_moment[20].im) * 1e-6);
    put("freestanding waves heave_sq_e12=");
    put_int(heave_micro);
    put(" bm_mid_sq_kn2m2=");
    put_int(bm_kn_m);
    put(" still_water_mid_kn_m=");
    put_int((long)(moment[20] / 1e3));
    put("\n");
    /* |heave| at R above the contact is small but not zero; the moment is tens of MN*m/m. */
    if (heave_micro <= 0 || bm_kn_m <= 0 || moment[20] >= 0.0) return 20;
    return 0;
}

static int run(void) {
    SsmlpSoil clay;
    SsmlpContactPatch patch;
    SsmlpMat6 k, a;
    SsmlpComplex b[6], x[6];
    int i, j;
    long k33;

    if (ssmlp_soil_preset(SSMLP_SOIL_CLAY, &clay, NULL) != SSMLP_STATUS_OK) return 1;
    patch.length_m = 10.0 * SSMLP_FOOT_M;
    patch.breadth_m = 59.06 * SSMLP_FOOT_M;
    patch.embedment_m = 1.0 * SSMLP_FOOT_M;
    patch.x_m = patch.y_m = patch.z_m = 0.0;
    if (ssmlp_soil_impedance(&clay, &patch, 0.0, &k, NULL, NULL, NULL) != SSMLP_STATUS_OK) return 2;
    /* soil.md section 11: K33 = 2.2740e5 kip/ft at the base. */
    k33 = (long)(k.m[2][2].re * SSMLP_FOOT_M / SSMLP_KIP_N + 0.5);
    put("freestanding k33_kip_ft=");
    put_int(k33);
    put("\n");
    if (k33 < 227350 || k33 > 227450) return 3;

    for (i = 0; i < 6; i++)
        for (j = 0; j < 6; j++) {
            a.m[i][j].re = (i == j) ? 5.0 : 0.25;
            a.m[i][j].im = (i == j) ? 1.0 : 0.0;
        }
    for (i = 0; i < 6; i++) { b[i].re = 1.0; b[i].im = 0.0; }
    if (ssmlp_lu6_solve(&a, b, 1, x, NULL, NULL) != SSMLP_STATUS_OK) return 4;
    /* Check the residual A x - b in integer millionths. */
    for (i = 0; i < 6; i++) {
        double rr = -b[i].re, ri = -b[i].im;
        for (j = 0; j < 6; j++) {
            rr += a.m[i][j].re * x[j].re - a.m[i][j].im * x[j].im;
            ri += a.m[i][j].re * x[j].im + a.m[i][j].im * x[j].re;
        }
        if (rr * rr + ri * ri > 1e-24) return 5;
    }
    put("freestanding lu6=ok\n");
    return analysis();
}

/* The kernel enters _start with the stack 16-byte aligned but no return address pushed;
 * realign so the compiler's SSE spills in callees are aligned. */
#if defined(__x86_64__)
__attribute__((force_align_arg_pointer))
#endif
void _start(void) { quit(run()); }
