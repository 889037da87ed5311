#include "kernel/vector_exp.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "kernel/exp_table.hpp"

#if defined(__AVX512F__) || (defined(__AVX2__) && defined(__FMA__))
#include <immintrin.h>
#endif

// GCC 12's AVX-512 intrinsics start from an uninitialised vector on purpose (GCC PR 105593).
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace uwx {

namespace {

// exp(x) = 2^(k/128) exp(r), k = round(128 x / ln 2), r = x - k ln2/128 in two parts, and
// exp(r) - 1 ~ r + C2 r^2 + C3 r^3 + C4 r^4 + C5 r^5. The constants are glibc's
// (sysdeps/ieee754/dbl-64/e_exp_data.c, EXP_TABLE_BITS 7, EXP_POLY_ORDER 5); the table is
// tools/gen_exp_table.py's.
constexpr double kInvLn2N = 0x1.71547652b82fep0 * 128;
constexpr double kNegLn2HiN = -0x1.62e42fefa0000p-8;
constexpr double kNegLn2LoN = -0x1.cf79abc9e3b3ap-47;
constexpr double kC2 = 0x1.ffffffffffdbdp-2;
constexpr double kC3 = 0x1.555555555543cp-3;
constexpr double kC4 = 0x1.55555cf172b91p-5;
constexpr double kC5 = 0x1.1111167a4d017p-7;
constexpr double kShift = 0x1.8p52;
// The table path holds for 2^-54 <= |x| < 512: the top 12 bits (sign off) in [kTopLo, kTopHi].
// Below it exp(x) = 1 + x; above it (and inf, nan) std::exp itself.
constexpr std::int64_t kTopLo = 0x3c9, kTopHi = 0x407;

#if defined(__AVX512F__)
constexpr std::size_t kLanes = 8;

void exp_lanes(const double* in, double* out, std::size_t m) {
  const __mmask8 live = static_cast<__mmask8>((1u << m) - 1u);
  const __m512d x = _mm512_maskz_loadu_pd(live, in);
  const __m512i top =
      _mm512_and_si512(_mm512_srli_epi64(_mm512_castpd_si512(x), 52), _mm512_set1_epi64(0x7ff));
  const __mmask8 tiny = _mm512_cmplt_epi64_mask(top, _mm512_set1_epi64(kTopLo));
  const __mmask8 large = _mm512_cmpgt_epi64_mask(top, _mm512_set1_epi64(kTopHi));
  const __m512d shift = _mm512_set1_pd(kShift);
  __m512d kd = _mm512_fmadd_pd(x, _mm512_set1_pd(kInvLn2N), shift);
  const __m512i ki = _mm512_castpd_si512(kd);
  kd = _mm512_sub_pd(kd, shift);
  __m512d r = _mm512_fmadd_pd(kd, _mm512_set1_pd(kNegLn2HiN), x);
  r = _mm512_fmadd_pd(kd, _mm512_set1_pd(kNegLn2LoN), r);
  const __m512i idx = _mm512_slli_epi64(_mm512_and_si512(ki, _mm512_set1_epi64(127)), 1);
  const auto* table = reinterpret_cast<const long long*>(detail::kExpTable);
  const __m512d tail = _mm512_castsi512_pd(_mm512_i64gather_epi64(idx, table, 8));
  const __m512i top_bits =
      _mm512_i64gather_epi64(_mm512_add_epi64(idx, _mm512_set1_epi64(1)), table, 8);
  const __m512d scale = _mm512_castsi512_pd(_mm512_add_epi64(top_bits, _mm512_slli_epi64(ki, 45)));
  const __m512d p1 = _mm512_fmadd_pd(r, _mm512_set1_pd(kC3), _mm512_set1_pd(kC2));
  const __m512d p2 = _mm512_fmadd_pd(r, _mm512_set1_pd(kC5), _mm512_set1_pd(kC4));
  const __m512d r2 = _mm512_mul_pd(r, r);
  const __m512d t1 = _mm512_fmadd_pd(p1, r2, _mm512_add_pd(r, tail));
  const __m512d tmp = _mm512_fmadd_pd(_mm512_mul_pd(r2, r2), p2, t1);
  __m512d y = _mm512_fmadd_pd(scale, tmp, scale);
  y = _mm512_mask_add_pd(y, tiny, x, _mm512_set1_pd(1.0));
  _mm512_mask_storeu_pd(out, live, y);
  for (unsigned k = 0, big = large & live; big != 0; ++k, big >>= 1)
    if (big & 1u) out[k] = std::exp(in[k]);
}
#elif defined(__AVX2__) && defined(__FMA__)
constexpr std::size_t kLanes = 4;

void exp_lanes(const double* in, double* out, std::size_t m) {
  double buf[kLanes] = {0, 0, 0, 0};
  std::memcpy(buf, in, m * sizeof(double));
  const __m256d x = _mm256_loadu_pd(buf);
  const __m256i top =
      _mm256_and_si256(_mm256_srli_epi64(_mm256_castpd_si256(x), 52), _mm256_set1_epi64x(0x7ff));
  const __m256i tiny = _mm256_cmpgt_epi64(_mm256_set1_epi64x(kTopLo), top);
  const __m256i large = _mm256_cmpgt_epi64(top, _mm256_set1_epi64x(kTopHi));
  const __m256d shift = _mm256_set1_pd(kShift);
  __m256d kd = _mm256_fmadd_pd(x, _mm256_set1_pd(kInvLn2N), shift);
  const __m256i ki = _mm256_castpd_si256(kd);
  kd = _mm256_sub_pd(kd, shift);
  __m256d r = _mm256_fmadd_pd(kd, _mm256_set1_pd(kNegLn2HiN), x);
  r = _mm256_fmadd_pd(kd, _mm256_set1_pd(kNegLn2LoN), r);
  const __m256i idx = _mm256_slli_epi64(_mm256_and_si256(ki, _mm256_set1_epi64x(127)), 1);
  const auto* table = reinterpret_cast<const long long*>(detail::kExpTable);
  const __m256d tail = _mm256_castsi256_pd(_mm256_i64gather_epi64(table, idx, 8));
  const __m256i top_bits =
      _mm256_i64gather_epi64(table, _mm256_add_epi64(idx, _mm256_set1_epi64x(1)), 8);
  const __m256d scale = _mm256_castsi256_pd(_mm256_add_epi64(top_bits, _mm256_slli_epi64(ki, 45)));
  const __m256d p1 = _mm256_fmadd_pd(r, _mm256_set1_pd(kC3), _mm256_set1_pd(kC2));
  const __m256d p2 = _mm256_fmadd_pd(r, _mm256_set1_pd(kC5), _mm256_set1_pd(kC4));
  const __m256d r2 = _mm256_mul_pd(r, r);
  const __m256d t1 = _mm256_fmadd_pd(p1, r2, _mm256_add_pd(r, tail));
  const __m256d tmp = _mm256_fmadd_pd(_mm256_mul_pd(r2, r2), p2, t1);
  __m256d y = _mm256_fmadd_pd(scale, tmp, scale);
  y = _mm256_blendv_pd(y, _mm256_add_pd(x, _mm256_set1_pd(1.0)), _mm256_castsi256_pd(tiny));
  _mm256_storeu_pd(buf, y);
  const int big = _mm256_movemask_pd(_mm256_castsi256_pd(large));
  for (std::size_t k = 0; k < m; ++k) out[k] = (big >> k) & 1 ? std::exp(in[k]) : buf[k];
}
#else
constexpr std::size_t kLanes = 1;

void exp_lanes(const double* in, double* out, std::size_t m) {
  for (std::size_t k = 0; k < m; ++k) out[k] = std::exp(in[k]);
}
#endif

}  // namespace

void exp_n(const double* x, double* y, std::size_t n) {
  std::size_t k = 0;
  for (; k + kLanes <= n; k += kLanes) exp_lanes(x + k, y + k, kLanes);
  if (k < n) exp_lanes(x + k, y + k, n - k);
}

const char* exp_n_path() {
  return kLanes == 8 ? "avx512" : kLanes == 4 ? "avx2" : "scalar";
}

}  // namespace uwx
