// The pair test of Engine::scan four candidates at a time with AVX2: the same IEEE operations in
// the same order as the scalar loop (no fused multiply-add: the build says -ffp-contract=off; sqrt
// and division are correctly rounded in both), and the earliest pair by a vector minimum that keeps
// the first of equal times, so the predictions are the same bits (test
// Engine.SimdPairTestChangesNoBit).
#include <cstddef>
#include <limits>

#include "core/units.hpp"
#include "particles/engine.hpp"

#ifdef GRANFLUX_SIMD_PAIR_TEST
#include <immintrin.h>
#endif

namespace granflux {

#ifdef GRANFLUX_SIMD_PAIR_TEST

bool Engine::simd_available() { return __builtin_cpu_supports("avx2"); }

namespace {
// dy > L/2 ? dy - L : dy < -L/2 ? dy + L : dy, as Engine::wrap_y does it.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d wrap(__m256d d, __m256d half,
                                                                __m256d length) {
  const __m256d above = _mm256_cmp_pd(d, half, _CMP_GT_OQ);
  const __m256d below = _mm256_cmp_pd(d, _mm256_sub_pd(_mm256_setzero_pd(), half), _CMP_LT_OQ);
  d = _mm256_blendv_pd(d, _mm256_sub_pd(d, length), above);
  return _mm256_blendv_pd(d, _mm256_add_pd(d, length), below);
}
}  // namespace

template <bool kWalls>
[[gnu::target("avx2")]] void Engine::scan_simd(int i, const int* cand, int count, double& best,
                                               int& partner) const {
  static_assert(offsetof(Disk, vx) == 16 && offsetof(Disk, vy) == 24 &&
                offsetof(Disk, ev_t) == 32 && offsetof(Disk, place) == 60);
  const Disk* d = d_.data();
  const double s = since_epoch(), vx = d[i].vx, vy = d[i].vy;
  const double x = d[i].x + vx * s, y = d[i].y + vy * s;
  const __m256d S = _mm256_set1_pd(s), X = _mm256_set1_pd(x), Y = _mm256_set1_pd(y);
  const __m256d VX = _mm256_set1_pd(vx), VY = _mm256_set1_pd(vy);
  const __m256d half_x = _mm256_set1_pd(0.5 * cfg_.Lx), length_x = _mm256_set1_pd(cfg_.Lx);
  const __m256d half_y = _mm256_set1_pd(0.5 * cfg_.Ly), length_y = _mm256_set1_pd(cfg_.Ly);
  const __m256d zero = _mm256_setzero_pd(), sigma2 = _mm256_set1_pd(kDiameter * kDiameter);
  const __m256d now = _mm256_set1_pd(now_);
  const __m256d inf = _mm256_set1_pd(std::numeric_limits<double>::infinity());
  const int leave = leave_to_partner_ ? 15 : 0;
  for (int k = 0; k < count; k += 4) {
    // Lanes past the end take i itself, which the test excludes.
    int j[4];
    for (int l = 0; l < 4; ++l) j[l] = k + l < count ? cand[k + l] : i;
    const int others = (j[0] != i) | (j[1] != i) << 1 | (j[2] != i) << 2 | (j[3] != i) << 3;
    // Rows (x, y, vx, vy) of the four records, transposed into one vector per quantity.
    const __m256d a0 = _mm256_load_pd(&d[j[0]].x), a1 = _mm256_load_pd(&d[j[1]].x);
    const __m256d a2 = _mm256_load_pd(&d[j[2]].x), a3 = _mm256_load_pd(&d[j[3]].x);
    const __m256d lo01 = _mm256_unpacklo_pd(a0, a1), hi01 = _mm256_unpackhi_pd(a0, a1);
    const __m256d lo23 = _mm256_unpacklo_pd(a2, a3), hi23 = _mm256_unpackhi_pd(a2, a3);
    const __m256d jx = _mm256_permute2f128_pd(lo01, lo23, 0x20);
    const __m256d jvx = _mm256_permute2f128_pd(lo01, lo23, 0x31);
    const __m256d jy = _mm256_permute2f128_pd(hi01, hi23, 0x20);
    const __m256d jvy = _mm256_permute2f128_pd(hi01, hi23, 0x31);
    __m256d rx = _mm256_sub_pd(X, _mm256_add_pd(jx, _mm256_mul_pd(jvx, S)));
    __m256d ry = _mm256_sub_pd(Y, _mm256_add_pd(jy, _mm256_mul_pd(jvy, S)));
    if constexpr (!kWalls) rx = wrap(rx, half_x, length_x);
    ry = wrap(ry, half_y, length_y);
    const __m256d ux = _mm256_sub_pd(VX, jvx), uy = _mm256_sub_pd(VY, jvy);
    const __m256d b = _mm256_add_pd(_mm256_mul_pd(rx, ux), _mm256_mul_pd(ry, uy));
    const __m256d u2 = _mm256_add_pd(_mm256_mul_pd(ux, ux), _mm256_mul_pd(uy, uy));
    const __m256d c =
        _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(rx, rx), _mm256_mul_pd(ry, ry)), sigma2);
    const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(b, b), _mm256_mul_pd(u2, c));
    const __m256d meets =
        _mm256_and_pd(_mm256_cmp_pd(b, zero, _CMP_LT_OQ), _mm256_cmp_pd(disc, zero, _CMP_GE_OQ));
    const int hits = _mm256_movemask_pd(meets) & others;
    // now + (c <= 0 ? 0 : c / (-b + sqrt(disc))); lanes that do not meet are never chosen. No
    // branch on the outcome of the test: it is random from pair to pair.
    const __m256d delay = _mm256_div_pd(c, _mm256_sub_pd(_mm256_sqrt_pd(disc), b));
    const __m256d t =
        _mm256_add_pd(now, _mm256_blendv_pd(delay, zero, _mm256_cmp_pd(c, zero, _CMP_LE_OQ)));
    // Pairs left to partners that change course first (see changes_course_before()).
    // The records' second halves: (ev_t, t_last, ctr | partner, partner_ctr | place).
    const __m256d b0 = _mm256_load_pd(&d[j[0]].ev_t), b1 = _mm256_load_pd(&d[j[1]].ev_t);
    const __m256d b2 = _mm256_load_pd(&d[j[2]].ev_t), b3 = _mm256_load_pd(&d[j[3]].ev_t);
    const __m256d elo01 = _mm256_unpacklo_pd(b0, b1), ehi01 = _mm256_unpackhi_pd(b0, b1);
    const __m256d elo23 = _mm256_unpacklo_pd(b2, b3), ehi23 = _mm256_unpackhi_pd(b2, b3);
    const __m256d their = _mm256_permute2f128_pd(elo01, elo23, 0x20);
    const __m256i types = _mm256_and_si256(
        _mm256_srli_epi64(_mm256_castpd_si256(_mm256_permute2f128_pd(ehi01, ehi23, 0x31)), 32),
        _mm256_set1_epi64x(Disk::kTypeMask));
    const int course = _mm256_movemask_pd(
        _mm256_castsi256_pd(_mm256_cmpgt_epi64(_mm256_set1_epi64x(kCellX), types)));
    const int left = _mm256_movemask_pd(_mm256_cmp_pd(their, t, _CMP_LT_OQ)) & course & leave;
    const int eligible = hits & ~left;
    // The earliest eligible time, first lane on ties (as the scalar fold with < finds it).
    const __m256i bits = _mm256_setr_epi64x(1, 2, 4, 8);
    const __m256d chosen = _mm256_castsi256_pd(
        _mm256_cmpeq_epi64(_mm256_and_si256(_mm256_set1_epi64x(eligible), bits), bits));
    const __m256d tt = _mm256_blendv_pd(inf, t, chosen);
    __m256d m = _mm256_min_pd(tt, _mm256_permute_pd(tt, 5));
    m = _mm256_min_pd(m, _mm256_permute2f128_pd(m, m, 1));
    const int first = _mm256_movemask_pd(_mm256_cmp_pd(tt, m, _CMP_EQ_OQ)) & eligible;
    const double earliest = _mm256_cvtsd_f64(m);
    const bool earlier = earliest < best;
    best = earlier ? earliest : best;
    partner = earlier ? j[__builtin_ctz(static_cast<unsigned>(first) | 8u)] : partner;
  }
}

template void Engine::scan_simd<true>(int, const int*, int, double&, int&) const;
template void Engine::scan_simd<false>(int, const int*, int, double&, int&) const;

#else

bool Engine::simd_available() { return false; }  // scan() never calls scan_simd()

#endif

}  // namespace granflux
