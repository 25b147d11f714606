#include "core/heights_avx2.h"

#include <atomic>
#include <limits>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace terrain::detail {
namespace {

std::atomic<bool> g_vector_kernel_enabled{true};

bool CpuHasAvx2() {
#if defined(__x86_64__)
  static const bool has_avx2 = __builtin_cpu_supports("avx2");
  return has_avx2;
#else
  return false;
#endif
}

}  // namespace

bool VectorBatchKernelActive() { return CpuHasAvx2() && g_vector_kernel_enabled.load(std::memory_order_relaxed); }

void SetVectorBatchKernel(bool enabled) { g_vector_kernel_enabled.store(enabled, std::memory_order_relaxed); }

namespace {
size_t DeferAll(size_t n, uint32_t* deferred, uint32_t* tiles_used) {
  for (size_t i = 0; i < n; ++i) {
    deferred[i] = uint32_t(i);
    if (tiles_used != nullptr) tiles_used[i] = uint32_t(-1);
  }
  return n;
}
}  // namespace

bool VectorKernelSupports(const GridBatchView& v) {
  // Rows, columns, tile indices and sample offsets in a tile live in 32-bit lanes.
  constexpr int64_t kMax = std::numeric_limits<int32_t>::max();
  return v.last_col + 1 <= kMax && v.last_row + 1 <= kMax && v.tile_stride > 0 && v.tile_stride % 8 == 0 &&
         v.tile_rows * v.tile_cols <= kMax / (v.tile_stride / 8) && v.tile_width * (v.tile_step_rows + 1) <= kMax;
}

#if defined(__x86_64__)
namespace {

constexpr double kEps = Surface::kBoundsEpsilonCells;

// Corner samples of four cells, widened to double, as loaded from the tiles.
struct Corners {
  __m256d a, b, c, d;
};

// Loads A, B (one word at the A sample) and C, D (the word one tile row
// below) for the lanes in `mask`: two gathers for four cells.
template <typename Sample>
[[gnu::target("avx2"), gnu::always_inline]] inline Corners LoadCorners(__m256i a_addr, __m256i c_addr, __m256i mask) {
  Corners k;
  if constexpr (sizeof(Sample) == 1) {
    // A 32-bit word holds a pair of 8-bit samples and two bytes more, which
    // must still be the tile's. The word at A ends inside the tile (A is not
    // on its last row); C is, so C D are the top two bytes of the word at
    // C - 2, which starts inside the tile (C is a whole row, at least two
    // samples, into it).
    const __m128i mask32 =
        _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(mask, _mm256_setr_epi32(0, 2, 4, 6, 0, 0, 0, 0)));
    const __m128i zero = _mm_setzero_si128();
    const __m256i cd_addr = _mm256_sub_epi64(c_addr, _mm256_set1_epi64x(2));
    const __m128i ab = _mm256_mask_i64gather_epi32(zero, static_cast<const int*>(nullptr), a_addr, mask32, 1);
    const __m128i cd = _mm256_mask_i64gather_epi32(zero, static_cast<const int*>(nullptr), cd_addr, mask32, 1);
    const __m128i byte = _mm_set1_epi32(0xFF);
    k.a = _mm256_cvtepi32_pd(_mm_and_si128(ab, byte));
    k.b = _mm256_cvtepi32_pd(_mm_and_si128(_mm_srli_epi32(ab, 8), byte));
    k.c = _mm256_cvtepi32_pd(_mm_and_si128(_mm_srli_epi32(cd, 16), byte));
    k.d = _mm256_cvtepi32_pd(_mm_srli_epi32(cd, 24));
  } else if constexpr (std::is_same_v<Sample, float>) {
    const __m256i zero = _mm256_setzero_si256();
    // Each 64-bit lane holds a pair of floats: [A B], [C D].
    const __m256i ab = _mm256_mask_i64gather_epi64(zero, static_cast<const long long*>(nullptr), a_addr, mask, 1);
    const __m256i cd = _mm256_mask_i64gather_epi64(zero, static_cast<const long long*>(nullptr), c_addr, mask, 1);
    const __m256i evens_then_odds = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
    const __m256 abs = _mm256_castsi256_ps(_mm256_permutevar8x32_epi32(ab, evens_then_odds));
    const __m256 cds = _mm256_castsi256_ps(_mm256_permutevar8x32_epi32(cd, evens_then_odds));
    k.a = _mm256_cvtps_pd(_mm256_castps256_ps128(abs));
    k.b = _mm256_cvtps_pd(_mm256_extractf128_ps(abs, 1));
    k.c = _mm256_cvtps_pd(_mm256_castps256_ps128(cds));
    k.d = _mm256_cvtps_pd(_mm256_extractf128_ps(cds, 1));
  } else {
    // The low dword of each 64-bit mask lane: the 32-bit gathers' mask.
    const __m128i mask32 =
        _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(mask, _mm256_setr_epi32(0, 2, 4, 6, 0, 0, 0, 0)));
    const __m128i zero = _mm_setzero_si128();
    // Each 32-bit lane holds a pair of 16-bit samples, little-endian: A low, B high.
    const __m128i ab = _mm256_mask_i64gather_epi32(zero, static_cast<const int*>(nullptr), a_addr, mask32, 1);
    const __m128i cd = _mm256_mask_i64gather_epi32(zero, static_cast<const int*>(nullptr), c_addr, mask32, 1);
    __m128i a, b, c, d;
    if constexpr (std::is_signed_v<Sample>) {
      a = _mm_srai_epi32(_mm_slli_epi32(ab, 16), 16);
      b = _mm_srai_epi32(ab, 16);
      c = _mm_srai_epi32(_mm_slli_epi32(cd, 16), 16);
      d = _mm_srai_epi32(cd, 16);
    } else {
      const __m128i low16 = _mm_set1_epi32(0xFFFF);
      a = _mm_and_si128(ab, low16);
      b = _mm_srli_epi32(ab, 16);
      c = _mm_and_si128(cd, low16);
      d = _mm_srli_epi32(cd, 16);
    }
    k.a = _mm256_cvtepi32_pd(a);
    k.b = _mm256_cvtepi32_pd(b);
    k.c = _mm256_cvtepi32_pd(c);
    k.d = _mm256_cvtepi32_pd(d);
  }
  return k;
}

// The scalar kernel's Decode, lane by lane: same operations, same order.
template <bool kNormalize>
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d Decode(__m256d raw, __m256d sample_max, __m256d scale,
                                                                  __m256d offset) {
  if constexpr (kNormalize) raw = _mm256_div_pd(raw, sample_max);
  return _mm256_add_pd(_mm256_mul_pd(raw, scale), offset);
}

// h = p + u * (x1 - y1) + v * (x2 - y2), evaluated left to right as the
// scalar kernel's triangle formulas are.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d Plane(__m256d p, __m256d u, __m256d x1, __m256d y1,
                                                                 __m256d v, __m256d x2, __m256d y2) {
  return _mm256_add_pd(_mm256_add_pd(p, _mm256_mul_pd(u, _mm256_sub_pd(x1, y1))),
                       _mm256_mul_pd(v, _mm256_sub_pd(x2, y2)));
}

template <typename Sample, bool kNormalize, Triangulation kTri>
[[gnu::target("avx2")]] size_t Kernel(const GridBatchView& v, const Point2* points, size_t n, double* out,
                                      uint32_t* deferred, uint32_t* tiles_used) {
  const __m256d origin_x = _mm256_set1_pd(v.origin_x), origin_z = _mm256_set1_pd(v.origin_z);
  const __m256d spacing_x = _mm256_set1_pd(v.spacing_x), spacing_z = _mm256_set1_pd(v.spacing_z);
  const __m256d max_c = _mm256_set1_pd(v.max_c), max_d = _mm256_set1_pd(v.max_d);
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  const __m256d eps = _mm256_set1_pd(kEps), one_minus_eps = _mm256_set1_pd(1 - kEps);
  const __m128i last_col = _mm_set1_epi32(int32_t(v.last_col)), last_row = _mm_set1_epi32(int32_t(v.last_row));
  const __m128i step_rows = _mm_set1_epi32(int32_t(v.tile_step_rows));
  const __m128i step_cols = _mm_set1_epi32(int32_t(v.tile_step_cols));
  const __m256d step_rows_d = _mm256_set1_pd(double(v.tile_step_rows));
  const __m256d step_cols_d = _mm256_set1_pd(double(v.tile_step_cols));
  const bool tile_shifts = v.tile_shift_rows >= 0 && v.tile_shift_cols >= 0;
  const __m128i shift_rows = _mm_cvtsi32_si128(tile_shifts ? v.tile_shift_rows : 0);
  const __m128i shift_cols = _mm_cvtsi32_si128(tile_shifts ? v.tile_shift_cols : 0);
  const __m128i tile_cols = _mm_set1_epi32(int32_t(v.tile_cols));
  const __m128i tile_width = _mm_set1_epi32(int32_t(v.tile_width));
  const int32_t stride_words = int32_t(v.tile_stride / 8);  // tile pointers are words this far apart
  const __m128i tile_stride = _mm_set1_epi32(stride_words);
  const long long* tile_words = static_cast<const long long*>(v.tiles);
  const __m128i no_tile = _mm_set1_epi32(-1);  // LazyTiles::kNoTile
  const __m256i row_bytes = _mm256_set1_epi64x(int64_t(v.tile_width) * int64_t(sizeof(Sample)));
  constexpr int kSampleShift = sizeof(Sample) == 1 ? 0 : sizeof(Sample) == 2 ? 1 : 2;
  // The scalar kernel's kSampleMax: normalize maps u8 and u16 to [0, 1].
  const __m256d sample_max = _mm256_set1_pd(sizeof(Sample) == 1 ? 255.0 : 65535.0);
  const __m256d scale = _mm256_set1_pd(v.scale), offset = _mm256_set1_pd(v.offset);
  const bool has_nodata = v.nodata == v.nodata;
  const __m256d nodata = _mm256_set1_pd(v.nodata);

  size_t deferred_count = 0;
  size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    // Four (x, z) pairs into an x vector and a z vector.
    const __m256d p01 = _mm256_loadu_pd(&points[i].x);      // x0 z0 x1 z1
    const __m256d p23 = _mm256_loadu_pd(&points[i + 2].x);  // x2 z2 x3 z3
    const __m256d x = _mm256_permute4x64_pd(_mm256_unpacklo_pd(p01, p23), 0xD8);
    const __m256d z = _mm256_permute4x64_pd(_mm256_unpackhi_pd(p01, p23), 0xD8);

    // LocateIn's arithmetic. Ordered compares: NaN is never in bounds.
    const __m256d c = _mm256_div_pd(_mm256_sub_pd(x, origin_x), spacing_x);
    const __m256d d = _mm256_div_pd(_mm256_sub_pd(origin_z, z), spacing_z);
    __m256d ok = _mm256_and_pd(_mm256_cmp_pd(c, zero, _CMP_GE_OQ), _mm256_cmp_pd(c, max_c, _CMP_LE_OQ));
    ok = _mm256_and_pd(ok, _mm256_and_pd(_mm256_cmp_pd(d, zero, _CMP_GE_OQ), _mm256_cmp_pd(d, max_d, _CMP_LE_OQ)));
    // Deferred lanes go on as cell (0, 0), so that every later step is defined.
    const __m256d cc = _mm256_and_pd(c, ok), dd = _mm256_and_pd(d, ok);
    const __m128i col = _mm_min_epi32(_mm256_cvttpd_epi32(cc), last_col);
    const __m128i row = _mm_min_epi32(_mm256_cvttpd_epi32(dd), last_row);
    const __m256d s = _mm256_sub_pd(cc, _mm256_cvtepi32_pd(col));
    const __m256d t = _mm256_sub_pd(dd, _mm256_cvtepi32_pd(row));
    // Within eps of a grid line the scalar kernel snaps: its case.
    ok = _mm256_and_pd(ok, _mm256_cmp_pd(_mm256_min_pd(s, t), eps, _CMP_GE_OQ));
    ok = _mm256_and_pd(ok, _mm256_cmp_pd(_mm256_max_pd(s, t), one_minus_eps, _CMP_LE_OQ));

    // The tile and the cell's A sample in it.
    __m128i tile_row, tile_col;
    if (tile_shifts) {
      tile_row = _mm_srl_epi32(row, shift_rows);
      tile_col = _mm_srl_epi32(col, shift_cols);
    } else {
      // Exact: for integers below 2^31 the rounded quotient truncates to the integer one.
      tile_row = _mm256_cvttpd_epi32(_mm256_div_pd(_mm256_cvtepi32_pd(row), step_rows_d));
      tile_col = _mm256_cvttpd_epi32(_mm256_div_pd(_mm256_cvtepi32_pd(col), step_cols_d));
    }
    const __m128i tile_index = _mm_add_epi32(_mm_mullo_epi32(tile_row, tile_cols), tile_col);
    const __m128i local_row = _mm_sub_epi32(row, _mm_mullo_epi32(tile_row, step_rows));
    const __m128i local_col = _mm_sub_epi32(col, _mm_mullo_epi32(tile_col, step_cols));
    const __m128i sample_index = _mm_add_epi32(_mm_mullo_epi32(local_row, tile_width), local_col);
    __m256i lanes = _mm256_castpd_si256(ok);
    const __m128i tile_word = stride_words == 1 ? tile_index : _mm_mullo_epi32(tile_index, tile_stride);
    const __m256i tile = _mm256_mask_i32gather_epi64(_mm256_setzero_si256(), tile_words, tile_word, lanes, 8);
    lanes = _mm256_andnot_si256(_mm256_cmpeq_epi64(tile, _mm256_setzero_si256()), lanes);  // holes, not resident
    if (tiles_used != nullptr) {
      const __m128i read = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(lanes, _mm256_setr_epi32(0, 2, 4, 6, 0, 0, 0, 0)));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(tiles_used + i), _mm_blendv_epi8(no_tile, tile_index, read));
    }
    const __m256i a_addr = _mm256_add_epi64(tile, _mm256_slli_epi64(_mm256_cvtepi32_epi64(sample_index), kSampleShift));
    const __m256i c_addr = _mm256_add_epi64(a_addr, row_bytes);
    const Corners raw = LoadCorners<Sample>(a_addr, c_addr, lanes);
    ok = _mm256_castsi256_pd(lanes);

    // A corner without data: the scalar kernel decides which triangles it breaks.
    if constexpr (std::is_floating_point_v<Sample>) {
      const __m256d nan = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(raw.a, raw.a, _CMP_UNORD_Q),
                                                    _mm256_cmp_pd(raw.b, raw.b, _CMP_UNORD_Q)),
                                       _mm256_or_pd(_mm256_cmp_pd(raw.c, raw.c, _CMP_UNORD_Q),
                                                    _mm256_cmp_pd(raw.d, raw.d, _CMP_UNORD_Q)));
      ok = _mm256_andnot_pd(nan, ok);
    }
    if (has_nodata) {
      const __m256d hole = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(raw.a, nodata, _CMP_EQ_OQ),
                                                     _mm256_cmp_pd(raw.b, nodata, _CMP_EQ_OQ)),
                                        _mm256_or_pd(_mm256_cmp_pd(raw.c, nodata, _CMP_EQ_OQ),
                                                     _mm256_cmp_pd(raw.d, nodata, _CMP_EQ_OQ)));
      ok = _mm256_andnot_pd(hole, ok);
    }

    const __m256d A = Decode<kNormalize>(raw.a, sample_max, scale, offset);
    const __m256d B = Decode<kNormalize>(raw.b, sample_max, scale, offset);
    const __m256d C = Decode<kNormalize>(raw.c, sample_max, scale, offset);
    const __m256d D = Decode<kNormalize>(raw.d, sample_max, scale, offset);
    // Both triangles of each cell, then the one the point is in (no branch:
    // for random points the scalar kernel's triangle test is a coin toss).
    __m256d h_bc, h_ad;
    if constexpr (kTri != Triangulation::kAD) {
      const __m256d upper = _mm256_cmp_pd(_mm256_add_pd(s, t), one, _CMP_LE_OQ);
      const __m256d abc = Plane(A, s, B, A, t, C, A);
      const __m256d dcb = Plane(D, _mm256_sub_pd(one, s), C, D, _mm256_sub_pd(one, t), B, D);
      h_bc = _mm256_blendv_pd(dcb, abc, upper);
    }
    if constexpr (kTri != Triangulation::kBC) {
      const __m256d upper = _mm256_cmp_pd(s, t, _CMP_GE_OQ);
      const __m256d abd = Plane(A, s, B, A, t, D, B);
      const __m256d adc = Plane(A, s, D, C, t, C, A);
      h_ad = _mm256_blendv_pd(adc, abd, upper);
    }
    __m256d h;
    if constexpr (kTri == Triangulation::kBC) {
      h = h_bc;
    } else if constexpr (kTri == Triangulation::kAD) {
      h = h_ad;
    } else {
      // UsesBC: the manifest's row + col even.
      const __m128i manifest_row = v.rows_run_north ? _mm_sub_epi32(last_row, row) : row;
      const __m128i odd = _mm_and_si128(_mm_add_epi32(manifest_row, col), _mm_set1_epi32(1));
      const __m256i bc = _mm256_cvtepi32_epi64(_mm_cmpeq_epi32(odd, _mm_setzero_si128()));
      h = _mm256_blendv_pd(h_ad, h_bc, _mm256_castsi256_pd(bc));
    }
    _mm256_storeu_pd(out + i, h);

    const int answered = _mm256_movemask_pd(ok);
    if (answered != 0xF) [[unlikely]] {
      for (int lane = 0; lane < 4; ++lane) {
        if (!(answered & (1 << lane))) deferred[deferred_count++] = uint32_t(i + size_t(lane));
      }
    }
  }
  for (; i < n; ++i) {
    deferred[deferred_count++] = uint32_t(i);
    if (tiles_used != nullptr) tiles_used[i] = uint32_t(-1);
  }
  return deferred_count;
}

template <typename Sample, bool kNormalize>
size_t ForTriangulation(const GridBatchView& v, const Point2* points, size_t n, double* out, uint32_t* deferred,
                        uint32_t* used) {
  switch (v.triangulation) {
    case Triangulation::kBC: return Kernel<Sample, kNormalize, Triangulation::kBC>(v, points, n, out, deferred, used);
    case Triangulation::kAD: return Kernel<Sample, kNormalize, Triangulation::kAD>(v, points, n, out, deferred, used);
    case Triangulation::kAlternating:
      return Kernel<Sample, kNormalize, Triangulation::kAlternating>(v, points, n, out, deferred, used);
  }
  return Kernel<Sample, kNormalize, Triangulation::kBC>(v, points, n, out, deferred, used);
}

}  // namespace

size_t HeightsVector(const GridBatchView& v, const Point2* points, size_t n, double* out, uint32_t* deferred,
                     uint32_t* used) {
  switch (v.type) {
    case SampleType::kU16:
      return v.normalize ? ForTriangulation<uint16_t, true>(v, points, n, out, deferred, used)
                         : ForTriangulation<uint16_t, false>(v, points, n, out, deferred, used);
    case SampleType::kI16: return ForTriangulation<int16_t, false>(v, points, n, out, deferred, used);
    case SampleType::kF32: return ForTriangulation<float, false>(v, points, n, out, deferred, used);
    case SampleType::kU8:
      return v.normalize ? ForTriangulation<uint8_t, true>(v, points, n, out, deferred, used)
                         : ForTriangulation<uint8_t, false>(v, points, n, out, deferred, used);
  }
  return DeferAll(n, deferred, used);
}

#else  // not x86-64: VectorBatchKernelActive() is false and this is never called

size_t HeightsVector(const GridBatchView&, const Point2*, size_t n, double*, uint32_t* deferred, uint32_t* used) {
  return DeferAll(n, deferred, used);
}

#endif

}  // namespace terrain::detail
