// C++ caller: the header as shipped, through its extern "C" block (cpp_compat), with the
// barge's clay impedance at the base (soil.md section 11: K33 = 2.2740e5 kip/ft).
#include <cstdio>
#include <array>
#include "ssmlp.h"

int main() {
    SsmlpSoil clay{};
    if (ssmlp_soil_preset(SSMLP_SOIL_CLAY, &clay, nullptr) != SSMLP_STATUS_OK) return 1;
    const SsmlpContactPatch patch{10.0 * SSMLP_FOOT_M, 59.06 * SSMLP_FOOT_M, 1.0 * SSMLP_FOOT_M, 0.0, 0.0, 0.0};
    SsmlpMat6 k{};
    const SsmlpStatus st = ssmlp_soil_impedance(&clay, &patch, 0.0, &k, nullptr, nullptr, nullptr);
    std::array<SsmlpComplex, 6> b{}, x{};
    b[2].re = k.m[2][2].re;  // unit heave displacement's force: solve back for it
    const SsmlpStatus st2 = ssmlp_lu6_solve(&k, b.data(), 1, x.data(), nullptr, nullptr);
    std::printf("cpp status=%d k33_kip_ft=%.6e lu_status=%d x3=%.12f name=%s\n", static_cast<int>(st),
                k.m[2][2].re * SSMLP_FOOT_M / SSMLP_KIP_N, static_cast<int>(st2), x[2].re,
                ssmlp_status_name(st));
    return 0;
}
