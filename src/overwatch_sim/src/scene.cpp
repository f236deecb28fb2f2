#include "scene.hpp"

#include <cmath>
#include <limits>

#include "geometry2d.hpp"

// CastWallOver has an AVX2 variant where simd_level.hpp says the build has them, run at
// SimdLevel kAvx2 (the default when the CPU has AVX2).
#if OVERWATCH_SIM_AVX2_VARIANTS
#include <immintrin.h>
#endif

namespace overwatch::sim {
namespace {

constexpr double kPanelStandoffM = 0.003;  // the panel sits this far in front of its wall

WallSegment MakeWall(const Segment& s, Material m) {
  const Eigen::Vector2d d = (s.b - s.a).normalized();
  return {s.a, s.b, Eigen::Vector2d(-d.y(), d.x()), m};
}

// Seen from in front, `a` is the viewer's left end of the panel.
WallSegment MakePanel(const Endpoint& e) {
  const Eigen::Vector2d n = geo::Direction(e.facing_rad);
  const Eigen::Vector2d right(-n.y(), n.x());
  const Eigen::Vector2d c = e.at + kPanelStandoffM * n;
  return {c - 0.5 * e.width_m * right, c + 0.5 * e.width_m * right, n, Material::kPanel};
}

}  // namespace

Scene::Scene(const Arena& arena) : panel_(MakePanel(arena.endpoint)) {
  for (const auto& s : arena.BorderWalls()) walls_.push_back(MakeWall(s, Material::kWall));
  for (const auto& s : arena.obstacles) walls_.push_back(MakeWall(s, Material::kObstacle));
  for (const auto& s : arena.cover) walls_.push_back(MakeWall(s, Material::kCover));
}

namespace {

// One wall against the ray: the same expressions as geo::RaySegment (so the same t and u, bit for
// bit), but most walls are rejected from the signs of the numerators, before any division: t <= 0
// when t's numerator is 0 or differs in sign from the denominator, s < 0 when s's numerator (not
// tiny, so that the quotient cannot underflow to -0) differs in sign, and s > 1 when |s| > 2.
// True (with *t and *s) when the wall is hit nearer than best_t.
inline bool HitNearer(const WallRayTerms& w, const Eigen::Vector2d& dir, double best_t, double* t,
                      double* s) {
  const double denom = dir.x() * w.ab.y() - dir.y() * w.ab.x();
  if (std::abs(denom) < 1e-12) return false;  // parallel
  if (w.t_num == 0 || (w.t_num < 0) != (denom < 0)) return false;
  const double s_num = w.ao.x() * dir.y() - w.ao.y() * dir.x();
  if (std::abs(s_num) > 1e-300 && (s_num < 0) != (denom < 0)) return false;
  if (std::abs(s_num) > 2 * std::abs(denom)) return false;
  *t = w.t_num / denom;
  if (*t <= 1e-9 || !(*t < best_t)) return false;
  *s = s_num / denom;
  return !(*s < 0.0 || *s > 1.0);
}

// Updates best / best_t when the wall is hit nearer than best_t.
inline void CastOne(const WallRayTerms& w, const Eigen::Vector2d& dir, Material material,
                    std::optional<RayHit>& best, double& best_t) {
  double t = 0;
  double s = 0;
  if (!HitNearer(w, dir, best_t, &t, &s)) return;
  best_t = t;
  best = RayHit{t, material, w.index, s};
}

WallRayTerms TermsOf(const WallSegment& wall, const Eigen::Vector2d& origin, int index) {
  const Eigen::Vector2d ab = wall.b - wall.a;
  const Eigen::Vector2d ao = wall.a - origin;
  return {ab, ao, ao.x() * ab.y() - ao.y() * ab.x(), index};
}

}  // namespace

std::optional<RayHit> Scene::CastWalls(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                       double max_t_m) const {
  std::optional<RayHit> best;
  double best_t = max_t_m;
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    CastOne(TermsOf(walls_[i], origin, static_cast<int>(i)), dir, walls_[i].material, best,
            best_t);
  }
  return best;
}

void Scene::WallTermsFrom(const Eigen::Vector2d& origin, std::vector<WallRayTerms>& out) const {
  out.clear();
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    const WallRayTerms terms = TermsOf(walls_[i], origin, static_cast<int>(i));
    if (terms.t_num != 0) out.push_back(terms);
  }
}

std::optional<RayHit> Scene::CastWalls(const std::vector<WallRayTerms>& terms,
                                       const Eigen::Vector2d& dir, double max_t_m) const {
  std::optional<RayHit> best;
  double best_t = max_t_m;
  for (const WallRayTerms& w : terms) {
    CastOne(w, dir, walls_[static_cast<std::size_t>(w.index)].material, best, best_t);
  }
  return best;
}

namespace {

// CastWallOver for rays [from, count), one at a time.
void CastWallOverScalar(const WallRayTerms& w, const Eigen::Vector2d* dirs, int from, int count,
                        double* best_t, int* best_index) {
  for (int k = from; k < count; ++k) {
    double t = 0;
    double s = 0;
    if (HitNearer(w, dirs[k], best_t[k], &t, &s)) {
      best_t[k] = t;
      best_index[k] = w.index;
    }
  }
}

#if OVERWATCH_SIM_AVX2_VARIANTS
#pragma GCC push_options
#pragma GCC target("avx2")
// HitNearer's tests on 4 rays at once: the same operations (products, differences, quotients,
// comparisons; no fused multiply-add, which this target does not enable), so the same hits, bit
// for bit; a lane's rejections only mask its update instead of returning early.
void CastWallOverAvx2(const WallRayTerms& w, const Eigen::Vector2d* dirs, int count,
                      double* best_t, int* best_index) {
  if (w.t_num == 0) return;  // HitNearer rejects every ray
  const __m256d abx = _mm256_set1_pd(w.ab.x());
  const __m256d aby = _mm256_set1_pd(w.ab.y());
  const __m256d aox = _mm256_set1_pd(w.ao.x());
  const __m256d aoy = _mm256_set1_pd(w.ao.y());
  const __m256d t_num = _mm256_set1_pd(w.t_num);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d parallel = _mm256_set1_pd(1e-12);
  const __m256d tiny = _mm256_set1_pd(1e-300);
  const __m256d near = _mm256_set1_pd(1e-9);
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d two = _mm256_set1_pd(2.0);
  const __m256d t_num_negative = _mm256_cmp_pd(t_num, zero, _CMP_LT_OQ);
  const __m128i index = _mm_set1_epi32(w.index);
  const __m256i odd_lanes = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
  int k = 0;
  for (; k + 4 <= count; k += 4) {
    const double* d = dirs[k].data();  // x0 y0 x1 y1 x2 y2 x3 y3
    const __m256d d01 = _mm256_loadu_pd(d);
    const __m256d d23 = _mm256_loadu_pd(d + 4);
    const __m256d dx = _mm256_permute4x64_pd(_mm256_unpacklo_pd(d01, d23), 0xD8);
    const __m256d dy = _mm256_permute4x64_pd(_mm256_unpackhi_pd(d01, d23), 0xD8);
    const __m256d denom = _mm256_sub_pd(_mm256_mul_pd(dx, aby), _mm256_mul_pd(dy, abx));
    const __m256d abs_denom = _mm256_andnot_pd(sign, denom);
    const __m256d denom_negative = _mm256_cmp_pd(denom, zero, _CMP_LT_OQ);
    // Kept: not parallel, t's numerator and denominator of one sign.
    __m256d keep = _mm256_andnot_pd(_mm256_xor_pd(t_num_negative, denom_negative),
                                    _mm256_cmp_pd(abs_denom, parallel, _CMP_NLT_UQ));
    const __m256d s_num = _mm256_sub_pd(_mm256_mul_pd(aox, dy), _mm256_mul_pd(aoy, dx));
    const __m256d abs_s_num = _mm256_andnot_pd(sign, s_num);
    const __m256d s_sign_differs =
        _mm256_xor_pd(_mm256_cmp_pd(s_num, zero, _CMP_LT_OQ), denom_negative);
    keep = _mm256_andnot_pd(_mm256_and_pd(_mm256_cmp_pd(abs_s_num, tiny, _CMP_GT_OQ),
                                          s_sign_differs),
                            keep);
    keep = _mm256_andnot_pd(
        _mm256_cmp_pd(abs_s_num, _mm256_mul_pd(two, abs_denom), _CMP_GT_OQ), keep);
    if (_mm256_movemask_pd(keep) == 0) continue;
    const __m256d best = _mm256_loadu_pd(best_t + k);
    const __m256d t = _mm256_div_pd(t_num, denom);
    keep = _mm256_and_pd(keep, _mm256_cmp_pd(t, near, _CMP_NLE_UQ));
    keep = _mm256_and_pd(keep, _mm256_cmp_pd(t, best, _CMP_LT_OQ));
    const __m256d s = _mm256_div_pd(s_num, denom);
    keep = _mm256_and_pd(keep, _mm256_cmp_pd(s, zero, _CMP_NLT_UQ));
    keep = _mm256_and_pd(keep, _mm256_cmp_pd(s, one, _CMP_NGT_UQ));
    if (_mm256_movemask_pd(keep) == 0) continue;
    _mm256_storeu_pd(best_t + k, _mm256_blendv_pd(best, t, keep));
    // The lanes' 64-bit masks as 32-bit ones (the low halves), for the indices.
    const __m128i keep32 = _mm256_castsi256_si128(
        _mm256_permutevar8x32_epi32(_mm256_castpd_si256(keep), odd_lanes));
    __m128i* at = reinterpret_cast<__m128i*>(best_index + k);
    _mm_storeu_si128(at, _mm_blendv_epi8(_mm_loadu_si128(at), index, keep32));
  }
  CastWallOverScalar(w, dirs, k, count, best_t, best_index);
}
#pragma GCC pop_options
#endif

}  // namespace

void Scene::CastWallOver(const WallRayTerms& w, const Eigen::Vector2d* dirs, int count,
                         double* best_t, int* best_index, SimdLevel level) {
#if OVERWATCH_SIM_AVX2_VARIANTS
  if (level >= SimdLevel::kAvx2) {
    CastWallOverAvx2(w, dirs, count, best_t, best_index);
    return;
  }
#endif
  (void)level;  // kScalar and kBaseline: no baseline vectors here
  CastWallOverScalar(w, dirs, 0, count, best_t, best_index);
}

std::optional<RayHit> Scene::CastAll(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                     double max_t_m, int exclude_robot) const {
  std::optional<RayHit> best = CastWalls(origin, dir, max_t_m);
  double best_t = best ? best->t_m : max_t_m;
  for (std::size_t i = 0; i < cylinders_.size(); ++i) {
    const Cylinder& c = cylinders_[i];
    if (c.robot >= 0 && c.robot == exclude_robot) continue;
    const auto t = geo::RayCircle(origin, dir, c.center, c.radius_m);
    if (t && *t < best_t) {
      best_t = *t;
      best = RayHit{*t, c.material, static_cast<int>(i), 0};
    }
  }
  return best;
}

double Scene::Clearance(const Eigen::Vector2d& p, int exclude_robot) const {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& w : walls_) d = std::min(d, geo::PointSegmentDistance(p, w.a, w.b));
  for (const auto& c : cylinders_) {
    if (c.robot < 0 || c.robot == exclude_robot) continue;
    d = std::min(d, (p - c.center).norm() - c.radius_m);
  }
  return d;
}

}  // namespace overwatch::sim
