// Sampling Velocity Obstacle planner in (v, w) for differential-drive robots: its inputs, its
// result and the planner. Its parameters are in vo_params.hpp, the geometry of one velocity
// obstacle in vo_cones.hpp.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vofleet/diff_drive.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/types.hpp"
#include "vofleet/vo_cones.hpp"
#include "vofleet/vo_params.hpp"

namespace vofleet {

/// A disc that moves at constant velocity over the horizon: another robot or a human.
struct MovingDisc {
  Vec2 position = Vec2::Zero();  ///< m
  Vec2 velocity = Vec2::Zero();  ///< m/s
  double radius_m = 0.3;         ///< > 0
  int id = -1;  ///< the caller's identity for it, stable across calls (-1: unknown)
  /// Another robot running this planner, which takes its share of the avoidance under
  /// `VoParams::reciprocity` rvo or hrvo, and in every mode at most half the gap to this robot
  /// within a control period, as this one does towards it, so that two robots that plan at the
  /// same time never touch. False (the default) for humans and anything else that is not known
  /// to react: those are always plain velocity obstacles.
  bool reciprocating = false;
};

/// What the planner knows of the robot it plans for.
struct PlannerRobot {
  Pose2 pose;
  Twist current;          ///< the command being executed (for the dynamic window)
  double radius_m = 0.3;  ///< footprint radius (m)
};

enum class PlanStatus {
  free,           ///< the preferred command is admissible and returned unchanged
  avoiding,       ///< the preferred command is in a cone; the best admissible sample is returned
  no_admissible,  ///< every sample is in a cone: the one with the longest time to collision
  invalid_input,  ///< non-finite or negative input: the command is a stop
  braking,        ///< the fallback's sample touches sooner than stopping takes: the stop
                  ///< (VoParams::passive_safety)
};
const char* to_string(PlanStatus status);

struct PlanResult {
  Twist command;                    ///< the safe (v, w)
  PlanStatus status = PlanStatus::free;
  int samples_evaluated = 0;        ///< samples whose cones were tested
  int obstacles_considered = 0;     ///< moving discs and static obstacles within range
  /// With no_admissible and braking: the longest time to first contact with the margins of any
  /// sample (s), capped at the horizon.
  double time_to_collision_s = 0.0;
};

/// Samples (v, w), maps each to the velocity it produces over the horizon, rejects those in a
/// truncated velocity obstacle (eq 12) of any moving disc or static obstacle, and returns the
/// admissible sample of least penalty. Samples are tested best-first: the first admissible one
/// in penalty order is the optimum, so most calls stop early.
///
/// The planner owns its buffers: after construction a call to `plan` allocates only when it is
/// given more moving discs, or has more static obstacles in range, than an earlier call (or
/// reserve()) made room for. Without acceleration limits its grid of samples is read only and
/// shared by every planner of the same sampling parameters and drive (a fleet's planners keep
/// one copy in the cache, not one each). With them the window moves at every call, and the
/// samples are those of a fixed lattice over the whole command range, at the window's own
/// steps, that lie within this call's window and the wheel limits: nothing is rebuilt as the
/// window moves (see vo_grid.cpp). Each planner keeps the lattice's columns it has met, at unit
/// speed, in a cache of its own sized at construction, so that a new control period costs a
/// refill and never an allocation. Planners may be copied and used from different threads (one
/// thread per planner).
class VoPlanner {
 public:
  /// Throws ConfigError when a parameter is out of range.
  VoPlanner(VoParams params, DiffDriveParams drive);

  /// `target` is the point the preferred command heads for (the look-ahead point or the
  /// slot), used for the heading term of the penalty. `dt_s` is the control period (> 0), used for
  /// the dynamic window when the drive has acceleration limits. `slot_ahead` (world frame, m),
  /// when given and VoParams::weight_slot > 0, is where the robot's formation slot will be
  /// slot_lookahead_s from now: it adds the slot term to the penalty (null: no slot term).
  PlanResult plan(const PlannerRobot& robot, const Twist& preferred, const Vec2& target,
                  const std::vector<MovingDisc>& moving, const std::vector<StaticObstacle>& statics,
                  double dt_s, const Vec2* slot_ahead = nullptr);
  /// The same on arrays (pointer and count), for callers that keep fixed buffers.
  PlanResult plan(const PlannerRobot& robot, const Twist& preferred, const Vec2& target,
                  const MovingDisc* moving, std::size_t moving_count, const StaticObstacle* statics,
                  std::size_t static_count, double dt_s, const Vec2* slot_ahead = nullptr);
  /// Sizes the buffers for up to `moving` discs given and `statics` obstacles in range, so that
  /// no later call allocates (the firmware controller calls it at construction).
  void reserve(std::size_t moving, std::size_t statics);

  const VoParams& params() const { return params_; }
  const DiffDriveParams& drive() const { return drive_; }

 private:
  // Everything below is sized at construction (or by reserve()); plan() only refills it.
  //
  // All samples share the piece times: piece k of the horizon spans [k, k + 1] * piece_s_, so
  // a piece is its start (robot frame, m) and its velocity (m/s). All pieces of one arc are
  // congruent (the same sub-arc turned), so one inflation a sample serves all its pieces.
  struct Piece {
    double start_x, start_y;  ///< m, robot frame, at the piece's start time
    double vel_x, vel_y;      ///< m/s, robot frame
  };
  /// Obstacles in range for the current call, in the robot's frame.
  struct NearDisc {
    double vel_x, vel_y;  ///< m/s, robot frame
    double radius_m;      ///< sum of radii plus the margin
    double contact_m;     ///< sum of radii alone: touching (in this frame, like radius_m)
    double distance_m;    ///< |position| now
    double distance_sq;   ///< distance_m^2
    bool inside_margin;   ///< already closer than radius_m: "gets no closer than now"
    double scale;         ///< real distance per distance in this frame: 1, or 2 for a reciprocal
                          ///< virtual disc (half-distances, see gather_moving())
    /// The disc could be touched within one control period, standing or moving on at its speed
    /// (real frame): the period tests apply.
    bool stop_check;
    double now_x, now_y;  ///< m, its real position now, robot frame
    double contact_real;  ///< sum of radii (m)
    double travel_m;      ///< how far it moves over the horizon, in this frame (m)
    double speed_mps;     ///< its real speed (m/s)
    bool reciprocating;   ///< MovingDisc::reciprocating: another robot that runs this planner
    /// For another robot within reach in the period: half the gap between them (m), as much of
    /// it as this one may take along the line between their centres within the period
    /// (keeps_to_half_gap); +inf otherwise.
    double half_gap_m;
    /// A sample beyond_reach() of the disc needs no test: true unless the disc is inside the
    /// margin or a period test applies to it (the stop test under neighbours_may_stop, the half
    /// gap to another robot).
    bool may_skip(bool may_stop) const { return !inside_margin && !(stop_check && (may_stop || reciprocating)); }
    /// Out of reach over the horizon of a sample that strays `inflation` (m) from its chords
    /// and travels `travel` (m) (the stop test looks at less).
    bool beyond_reach(double inflation, double travel) const {
      return distance_m - (radius_m + inflation) > travel + travel_m;
    }
    /// The squared distance a sample's chords must keep from the disc's centre: the sum of
    /// radii, margin and inflation; inside the margin the chord may come no closer than now,
    /// and its arc, which strays from the chord by up to the inflation, must not reach contact
    /// (the sum of radii) either: close to contact only arcs that stray less (straight lines,
    /// turns on the spot) remain.
    double limit_sq(double inflation) const {
      const double r = radius_m + inflation, c = contact_m + inflation, now = distance_sq - 1e-12;
      return !inside_margin ? r * r : distance_m < contact_m ? now : (now < c * c ? c * c : now);
    }
  };
  struct NearStatic {
    const StaticObstacle* obstacle;
    double distance_m;  ///< from the robot's centre to the obstacle now
    /// Its edges, for a cheap bound that spares most tests the distance.
    EdgeBound edges;
  };
  // What the tests against moving discs read of a sample, together, as the search visits the
  // samples out of memory order.
  struct SampleMotion {
    double inflation_m = 0.0;  // largest arc-to-chord deviation of its pieces (horizon_s)
    double travel_m = 0.0;     // |v| * horizon_s: the farthest any of its points gets
  };
  // Its motion over the control period (period_s_), for the period tests.
  struct PeriodMotion {
    double vx = 0.0, vy = 0.0;  // chord / period_s_ (m/s, robot frame)
    double inflation_m = 0.0;   // bound of the arc-to-chord deviation
  };
  /// Everything about a set of samples that depends on the parameters and the window alone
  /// (structure of arrays, for the penalty pass).
  struct SampleSet {
    std::vector<Twist> twist;
    std::vector<char> usable;            // within the window and the wheel limits
    Eigen::ArrayXd dir_x, dir_y;         // unit direction it drives over the horizon (robot frame)
    Eigen::ArrayXd chord_vx, chord_vy;   // chord over the horizon / horizon (robot frame, m/s)
    Eigen::ArrayXd chord_speed;          // |chord| / horizon (m/s)
    Eigen::ArrayXd ahead_x, ahead_y;     // position at slot_lookahead_s (robot frame, m)
    std::vector<SampleMotion> motion;
    std::vector<double> static_inflation;  // m, over static_horizon_s
    std::vector<Piece> pieces;           // arc_segments per sample, over horizon_s
    std::vector<Piece> static_pieces;    // arc_segments per sample, over static_horizon_s
    // The grid's pieces again as structure of arrays, for cone_filter: lanes[(4 k + f) n + i]
    // is field f (start_x, start_y, vel_x, vel_y) of piece k of sample i; and each sample's
    // inflation_m and travel_m (SampleMotion). Filled for grids only.
    std::vector<double> lanes, inflation_lane, travel_lane;
    std::size_t lane_n = 0;  // samples per lane
    struct PieceLanes {
      const double *start_x, *start_y, *vel_x, *vel_y;
    };
    PieceLanes piece_lanes(std::size_t k) const {
      const double* f = &lanes[4 * k * lane_n];
      return {f, f + lane_n, f + 2 * lane_n, f + 3 * lane_n};
    }
    void resize(std::size_t n, std::size_t pieces_per_sample);
  };
  // With acceleration limits (vo_grid.cpp): one axis of the lattice. Where the window is
  // narrower than the range (2 a dt < range) its values are the multiples of the window's own
  // step, 2 a dt / (samples - 1), strictly inside the range, and the range's two ends; where it
  // is not, they are the grid's: `samples` values from one end to the other.
  struct LatticeAxis {
    double lo = 0.0, hi = 0.0;  // the range
    double step = 0.0;          // 0: the grid's values
    long long first = 0, last = -1;  // the multiples k * step inside the range: k in [first, last]
    long long samples = 2;
    /// Over [lo, hi] for a window half_width either side of the current command (+inf: no
    /// limit), `samples` values across a whole window.
    static LatticeAxis over(double lo, double hi, double half_width, int samples);
    long long size() const { return step > 0.0 ? last - first + 3 : samples; }
    double value(long long j) const;
    /// The values within [a, b]: from j0, count of them.
    void select(double a, double b, long long& j0, long long& count) const;
  };
  // One column of the lattice (one w), at v = 1: every lattice sample is its column's row v
  // times this (see fill_column()).
  struct Column {
    long long key = -1;  // its index on the lattice's w axis (-1: empty slot)
    double w = 0.0;
    double inflation_m = 0.0, static_inflation_m = 0.0;  // times |v|
    double chord_vx = 0.0, chord_vy = 0.0, chord_speed = 0.0, ahead_x = 0.0, ahead_y = 0.0;
    // The direction it drives over the horizon for v > 0, v < 0 and v = 0 (x, y).
    double dir[3][2] = {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
    PeriodMotion period;  // times v (inflation_m times |v|)
  };
  // The samples (vo_samples.cpp), and the grid of them with its cache (vo_grid.cpp).
  void fill_sample(SampleSet& set, std::size_t index, const Twist& twist, bool with_static_pieces) const;
  // fill_sample's two parts: what the cone tests read, and what the penalty reads.
  void fill_motion(SampleSet& set, std::size_t index, const Twist& twist, bool with_static_pieces) const;
  void fill_heading(SampleSet& set, std::size_t index) const;
  void fill_pieces(Piece* pieces, double& inflation_m, const Twist& twist, double horizon_s) const;
  /// The sample's motion over one control period (dt_s): its chord velocity and the largest
  /// distance between the arc and the chord point moving with it. Recomputed for every sample
  /// when the control period changes.
  void fill_period(std::size_t index);
  PeriodMotion period_of(const Twist& twist) const;
  void fill_grid(SampleSet& set, const VelocityWindow& window) const;
  std::shared_ptr<const SampleSet> shared_grid(const VelocityWindow& window) const;
  void build_grid(const VelocityWindow& window);
  // The lattice (vo_grid.cpp, vo_samples.cpp): its axes for a control period, the column of
  // lattice index j in the planner's cache (filled if it is not there), one column's unit
  // data, and this call's samples as the grid reads them (after the free test: a call whose
  // preferred command is free needs none of it).
  void set_lattice_axes(double dt_s);
  std::size_t cached_column(long long j);
  void fill_column(Column& column, Piece* pieces, Piece* static_pieces, double w) const;
  void prepare_grid();
  void lattice_lanes();
  bool within_wheel_limits(const Twist& t) const;
  // Sample i of this planner: the grid's for i < grid_count_, else this call's (extra_). With
  // acceleration limits the first lattice_count_ are the lattice's, whose pieces, static pieces
  // and period motion are their column's times v.
  const SampleSet& grid() const { return grid_ ? *grid_ : own_grid_; }
  const SampleSet& set_of(std::size_t i) const { return i < grid_count_ ? grid() : extra_; }
  std::size_t in_set(std::size_t i) const { return i < grid_count_ ? i : i - grid_count_; }
  const Twist& sample_twist(std::size_t i) const { return set_of(i).twist[in_set(i)]; }
  const SampleMotion& sample_motion(std::size_t i) const { return set_of(i).motion[in_set(i)]; }
  /// Its pieces: stored, or (lattice samples) copied into `scratch` (pieces_per_sample_ long).
  const Piece* sample_pieces(std::size_t i, Piece* scratch) const {
    return i < lattice_count_ ? lattice_pieces(i, scratch) : &set_of(i).pieces[in_set(i) * pieces_per_sample_];
  }
  const Piece* sample_static_pieces(std::size_t i, Piece* scratch) const {
    return i < lattice_count_ ? lattice_static_pieces(i, scratch)
                              : &set_of(i).static_pieces[in_set(i) * pieces_per_sample_];
  }
  double sample_static_inflation(std::size_t i) const { return set_of(i).static_inflation[in_set(i)]; }
  PeriodMotion sample_period(std::size_t i) const { return i < lattice_count_ ? lattice_period(i) : period_[i]; }
  const Piece* lattice_pieces(std::size_t i, Piece* scratch) const;
  const Piece* lattice_static_pieces(std::size_t i, Piece* scratch) const;
  const Piece* scaled_pieces(const std::vector<Piece>& unit_pieces, std::size_t i, Piece* scratch) const;
  PeriodMotion lattice_period(std::size_t i) const;
  // The test of one sample against this call's obstacles (vo_admissible.cpp).
  bool admissible(std::size_t index, const Pose2& pose);
  bool statics_admissible(std::size_t index, const Pose2& pose) const;
  /// True when, during the control period, the sample keeps out of contact plus extra_m (m) with
  /// disc d held where it is now (already closer: gets no closer). With extra_m = 0 it is the
  /// test of VoParams::neighbours_may_stop; with the disc's speed times the period, every place
  /// the disc can reach is kept out of (passive safety's test of the fallback).
  bool clear_within_period(std::size_t index, const NearDisc& d, double extra_m) const;
  bool keeps_to_half_gap(std::size_t index, const NearDisc& d) const;
  // The same tests on every grid sample at once, vectorised (vo_filters.cpp).
  void cone_filter(std::size_t disc);
  void contact_filter(std::size_t disc, double until_s);
  void sweep_pieces(std::size_t disc, bool now, double until_s);
  // Time to contact (vo_contact.cpp).
  /// Time (s) to the first contact of the sample with any obstacle in range (the sum of radii
  /// plus the margin, or without the margin), capped at the horizon; stops early (returning a
  /// value <= cutoff_s) once it is at or below cutoff_s. With `first_disc`, the moving discs are
  /// tried from *first_disc on (wrapping round), and when one of them stops it early it is
  /// stored there: samples near in the search are mostly dropped by the same disc. A time above
  /// cutoff_s is the least over all discs, whatever the order.
  double time_to_collision(std::size_t index, const Pose2& pose, double cutoff_s, bool with_margin = true,
                           std::size_t* first_disc = nullptr) const;
  /// The least distance (m) the sample's pieces keep from any obstacle in range during
  /// [0, until_s], beyond the sum of radii plus the margin (negative: inside the margin); once
  /// it is below floor_m, a value below floor_m (its obstacles so far).
  double predicted_clearance(std::size_t index, const Pose2& pose, double until_s,
                             double floor_m = -std::numeric_limits<double>::infinity()) const;

  // The steps of plan(), in the order it takes them (each in the file named).
  /// Window (vo_grid.cpp): the samples' period motion for dt_s, the window of commands reachable
  /// within dt_s, and the grid over it (without acceleration limits it never moves; with them,
  /// the lattice's rows and columns within it, their samples made by prepare_grid()).
  VelocityWindow update_window(const PlannerRobot& robot, double dt_s);
  /// Samples (vo_samples.cpp): the preferred command within the window, as sample pref_index()
  /// (its motion: its heading only once it is not free).
  Twist preferred_sample(const PlannerRobot& robot, const Twist& preferred, const VelocityWindow& window,
                         double dt_s);
  /// Cones (vo_cones.cpp): the moving discs within range that the robot could reach within the
  /// horizon, in its frame (near_moving_, near_piece_x_, near_piece_y_); true when the period
  /// tests apply to one of them (NearDisc::stop_check).
  bool gather_moving(const PlannerRobot& robot, const VelocityWindow& window, const MovingDisc* moving,
                     std::size_t moving_count, double dt_s);
  /// Cones (vo_cones.cpp): the static obstacles within reach (near_statics_).
  void gather_statics(const PlannerRobot& robot, const VelocityWindow& window, const StaticObstacle* statics,
                      std::size_t static_count);
  /// Samples (vo_samples.cpp): what the tests against this call's obstacles read of this call's
  /// sample `index` (pref_index() or align_index()): its period motion when `period_tests`, its
  /// static pieces when a static obstacle is in range.
  void complete_extra_sample(std::size_t index, bool period_tests);
  /// Samples (vo_samples.cpp): the turn on the spot towards the target, as sample align_index().
  void add_align_sample(const PlannerRobot& robot, const Vec2& target, const VelocityWindow& window,
                        bool period_tests);
  /// Penalty (vo_choice.cpp): penalty_ of every sample (VoParams::weight_command and after).
  void fill_penalties(const PlannerRobot& robot, const Vec2& target, const Vec2* slot_ahead);
  /// Choice (vo_choice.cpp): the samples scattered into penalty buckets, each in index order
  /// (order_ empty, the preferred and unusable samples in the bucket never searched).
  void order_by_penalty();
  /// Choice (vo_choice.cpp): the first admissible sample in penalty order, or no_sample; counts
  /// into `samples_evaluated` the samples a search in that order goes through. With none it
  /// leaves every searched sample in order_.
  std::size_t first_admissible(const Pose2& pose, int& samples_evaluated);
  /// Fallback (vo_fallback.cpp): with no sample admissible, the one that stays clear longest (see
  /// PlanStatus::no_admissible) and its time to contact with the margins.
  struct Fallback {
    std::size_t index;
    double time_to_collision_s;
  };
  Fallback fallback(const Pose2& pose, double dt_s);
  /// Fallback (vo_fallback.cpp): passive safety's test of the fallback's sample: true when the
  /// robot must stop instead (VoParams::passive_safety).
  bool must_brake(std::size_t index, const PlannerRobot& robot, double dt_s) const;
  // The stop command is the grid's last sample; the preferred and align samples follow it.
  std::size_t stop_index() const { return grid_count_ - 1; }
  std::size_t pref_index() const { return grid_count_; }
  std::size_t align_index() const { return grid_count_ + 1; }
  static constexpr std::size_t no_sample = static_cast<std::size_t>(-1);

  VoParams params_;
  DiffDriveParams drive_;
  std::size_t pieces_per_sample_ = 1;
  std::size_t sample_count_ = 0;       // grid_count_ + 2: the preferred and align samples
  std::size_t grid_count_ = 0;         // linear_samples * angular_samples, then stop (with
                                       // acceleration limits: this call's lattice_count_ + 1)
  double piece_s_ = 0.0, static_piece_s_ = 0.0;
  std::shared_ptr<const SampleSet> grid_;  // shared by planners of the same grid, or null:
  SampleSet own_grid_;                 // this planner's own (acceleration limits): this call's
                                       // lattice samples, then the stop
  SampleSet extra_;                    // this call's preferred and align samples
  std::vector<PeriodMotion> period_;   // per sample
  Eigen::ArrayXd penalty_;
  Eigen::ArrayXi bucket_of_;           // per sample, this call's bucket
  std::vector<double> ttc_;            // per sample, time to collision (no admissible sample)
  std::vector<double> limit_;          // per grid sample, the filters' scratch
  std::vector<double> hit_;            // per grid sample, the filters' answer (0 or 1)
  std::size_t fallback_hint_ = static_cast<std::size_t>(-1);  // the last call's fallback sample
  int last_evaluated_ = 0;             // samples_evaluated of the last call
  double period_s_ = 0.0;              // the control period the samples' period data are for
  VelocityWindow grid_window_{};       // the window the grid was built for
  bool grid_valid_ = false;
  // The lattice (acceleration limits only; vo_grid.cpp).
  bool lattice_ = false;
  LatticeAxis v_axis_, w_axis_;
  long long row0_ = 0, col0_ = 0;      // this call's first row and column within the window
  std::size_t rows_ = 0, cols_ = 0;    // and how many: lattice_count_ = rows_ * cols_
  std::size_t lattice_count_ = 0;      // 0 without acceleration limits
  bool grid_prepared_ = false;         // prepare_grid() done for this call
  bool lanes_ready_ = false;           // lattice_lanes() done for this call
  std::vector<Column> columns_;        // the cache: lattice column j in slot j % size
  std::vector<Piece> column_pieces_, column_static_pieces_;  // pieces_per_sample_ per slot
  std::vector<std::size_t> rect_slot_;  // per column of this call, its slot
  std::vector<double> rect_v_;         // per row of this call, its v
  // This call's columns as arrays, for the penalty pass: chord velocity and speed, the three
  // directions, the position at slot_lookahead_s.
  Eigen::ArrayXd rect_cvx_, rect_cvy_, rect_cs_, rect_dir_[3][2], rect_ahx_, rect_ahy_;
  // And what prepare_grid() scales by each row's v: w, the inflations, the pieces as lanes
  // ([(4 k + f) cols_ + c], as SampleSet::lanes).
  std::vector<double> rect_w_, rect_inflation_, rect_static_inflation_, rect_pieces_;
  Column stop_column_;                 // the stop command's column (any w), made again when it moves
  std::vector<Piece> stop_pieces_, stop_static_pieces_;
  bool stop_valid_ = false;
  // Best-first order: samples scattered into penalty buckets (monotone in the penalty), each
  // bucket in index order.
  std::vector<int> order_;             // the samples searched, bucket by bucket
  std::vector<int> candidates_;        // the fallback's, in (penalty, index) order
  std::vector<int> bucket_items_;      // samples grouped by bucket
  std::vector<int> bucket_start_;      // bucket b holds bucket_items_[start[b], start[b + 1])
  int bucket_count_ = 1;               // buckets searched (one more holds the samples left out)
  std::vector<NearDisc> near_moving_;
  std::vector<double> near_piece_x_, near_piece_y_;  // disc j at piece k's start: [j * m + k]
  std::size_t last_blocker_ = 0;       // disc that rejected the last sample: tested first
  std::size_t last_dropper_ = 0;       // the same for the fallback's times to contact
  std::vector<NearStatic> near_statics_;
  double heading_cos_ = 1.0, heading_sin_ = 0.0;  // of this call's pose: robot frame to world
  double robot_radius_ = 0.0;
  // safety_margin_m plus the uncertainty inflation: the margin of every moving disc.
  double moving_margin_m_ = 0.0;
};

}  // namespace vofleet
