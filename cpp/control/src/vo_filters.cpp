// The vectorised passes: one disc against every grid sample at once, for the search (the
// disc's cone, cone_filter) and for the fallback (surely touching before a time,
// contact_filter). cone_pass and comes_within are always inlined into grid_pass, which is
// built once per instruction set (VOFLEET_SIMD_CLONES): they stay together in this file.
#include <algorithm>
#include <cstddef>

#include "vo_internal.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

using vo_internal::comes_within;
using vo_internal::inf;

namespace {

// The passes over many samples at once: piece k of every sample (structure of arrays: its
// start sx, sy and velocity vx, vy) against one disc (at px, py at the piece's start, moving at
// dvx, dvy). The arrays do not overlap, so that GCC vectorises the loops (see CMakeLists.txt).

/// hit[i] = 1 where the piece comes within sqrt(limit[i]) of the disc within `span` (s) of its
/// start (comes_within<Now>); else kept.
template <bool Now>
inline __attribute__((always_inline)) void cone_pass(std::size_t n, double px, double py, const double* __restrict sx,
                                                     const double* __restrict sy, const double* __restrict vx,
                                                     const double* __restrict vy, double dvx, double dvy, double span,
                                                     const double* __restrict limit, double* __restrict hit) {
  for (std::size_t i = 0; i < n; ++i) {
    const double hit_i = hit[i];
    hit[i] = comes_within<Now>(px, py, sx[i], sy[i], vx[i], vy[i], dvx, dvy, span, limit[i]) ? 1.0 : hit_i;
  }
}

// With GCC on x86-64 grid_pass is built twice, for AVX2 (four doubles at a time) and for the
// baseline (two), and the loader picks the one the CPU runs (cone_pass and comes_within are
// always inlined, so that each clone has its own). AVX2 without FMA rounds every operation as
// SSE2 does, so the answers do not depend on the machine (a build with -mfma or -march=native
// contracts products into FMAs everywhere: its answers are its own anyway). With the AVX2 clone
// the planner took 6-8 % less time at n = 10 and 100 and 5 % less in the crowd (the same calls
// on two planner sets in one process). GCC 12 vectorises these loops at -O3 only (Release, the
// default build type); at -O2 (RelWithDebInfo) its cheap cost model leaves both clones scalar.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)
#define VOFLEET_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VOFLEET_SIMD_CLONES
#endif
/// cone_pass<now> over the grid's samples.
VOFLEET_SIMD_CLONES void grid_pass(bool now, std::size_t n, double px, double py, const double* __restrict sx,
                                   const double* __restrict sy, const double* __restrict vx,
                                   const double* __restrict vy, double dvx, double dvy, double span,
                                   const double* __restrict limit, double* __restrict hit) {
  if (now) {
    cone_pass<true>(n, px, py, sx, sy, vx, vy, dvx, dvy, span, limit, hit);
  } else {
    cone_pass<false>(n, px, py, sx, sy, vx, vy, dvx, dvy, span, limit, hit);
  }
}

}  // namespace

// The first test of admissible() for disc j (its cone over the horizon) on every grid sample
// at once, in the same arithmetic: hit_[i] is 1 when the disc's cone alone rules sample i out.
void VoPlanner::cone_filter(std::size_t j) {
  lattice_lanes();  // (with acceleration limits, this call's samples into the lanes)
  const SampleSet& g = grid();
  const std::size_t n = grid_count_;
  const NearDisc d = near_moving_[j];  // (a copy: the stores below cannot change it)
  const bool may_skip = d.may_skip(params_.neighbours_may_stop);
  const double* inflation = g.inflation_lane.data();
  const double* travel = g.travel_lane.data();
  double* limit = limit_.data();
  double* hit = hit_.data();
  for (std::size_t i = 0; i < n; ++i) {
    limit[i] = d.limit_sq(inflation[i]);
    hit[i] = 0.0;
  }
  sweep_pieces(j, true, inf);
  if (!may_skip) return;
  for (std::size_t i = 0; i < n; ++i) hit[i] = d.beyond_reach(inflation[i], travel[i]) ? 0.0 : hit[i];
}

// For the fallback's search: hit_[i] is 1 when grid sample i surely touches disc j (with the
// margins, as time_to_collision counts) before until_s, so that its time to contact is below
// that. Surely: its path must enter the disc shrunk by a part in 1e9, which no rounding of the
// contact time's square root can undo; a sample that only grazes the disc is left to
// time_to_collision. Division- and root-free like cone_filter, and vectorised the same way.
void VoPlanner::contact_filter(std::size_t j, double until_s) {
  lattice_lanes();
  const SampleSet& g = grid();
  const std::size_t n = grid_count_;
  const NearDisc d = near_moving_[j];  // (a copy: the stores below cannot change it)
  const double reach = std::min(d.radius_m, d.distance_m) * (1.0 - 1e-9);
  const double* inflation = g.inflation_lane.data();
  double* limit = limit_.data();
  double* hit = hit_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = reach + inflation[i] * (1.0 - 1e-9);
    limit[i] = r * r;
    hit[i] = 0.0;
  }
  sweep_pieces(j, false, until_s);
}

// grid_pass of disc j against every grid sample's pieces that start before until_s, each over
// its part before until_s (all of every piece for until_s = +inf), with limit_ and into hit_.
void VoPlanner::sweep_pieces(std::size_t j, bool now, double until_s) {
  const SampleSet& g = grid();
  const std::size_t n = grid_count_, m = pieces_per_sample_;
  const NearDisc& d = near_moving_[j];
  for (std::size_t k = 0; k < m; ++k) {
    const double start_s = piece_s_ * static_cast<double>(k);
    if (start_s >= until_s) break;
    const double px = near_piece_x_[j * m + k], py = near_piece_y_[j * m + k];
    const SampleSet::PieceLanes l = g.piece_lanes(k);
    grid_pass(now, n, px, py, l.start_x, l.start_y, l.vel_x, l.vel_y, d.vel_x, d.vel_y,
              std::min(piece_s_, until_s - start_s), limit_.data(), hit_.data());
  }
}

}  // namespace vofleet
