#pragma once
/// The unsteady vortex-lattice method (Katz & Plotkin §13.12, paper §4.1.1)
/// for thin lifting surfaces on one rigid body in prescribed motion.
///
/// Every step n (time t_n = start + n dt): move the surfaces to t_n, shed a
/// wake row at the trailing edge, solve the zero-normal-flow condition at the
/// collocation points for the ring circulations with the buffer wake tied to
/// the trailing-edge panels (Kutta condition), compute the loads, then move
/// the wake nodes with the local velocity (free wake) or the free stream
/// (rigid wake) and drop rows older than the cut-off age.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rotornoise/aero/biot_savart_work.hpp"
#include "rotornoise/aero/bound_surface.hpp"
#include "rotornoise/aero/lattice_snapshot.hpp"
#include "rotornoise/aero/refined_lu_solver.hpp"
#include "rotornoise/aero/uvlm_settings.hpp"
#include "rotornoise/aero/uvlm_stage_times.hpp"
#include "rotornoise/aero/wake.hpp"
#include "rotornoise/backends/backend.hpp"
#include "rotornoise/kinematics/surface_kinematics.hpp"

namespace rotornoise::aero {

/// One lifting surface: its mesh in its own frame and how that frame moves.
struct SurfaceSetup {
  std::string name;
  geometry::SurfaceMesh mesh_surface;
  std::shared_ptr<const kinematics::SurfaceKinematics> kinematics;
  /// s: this surface's wake rows older than this are removed, besides the
  /// global WakeSettings::cutoff_age (a rotor's cut-off in its own revolutions).
  double wake_cutoff_age = std::numeric_limits<double>::infinity();
  /// s: this surface's wake rows become contours from this age on (with
  /// FarWakeModel::contours), besides WakeSettings::contour_transition_age.
  double contour_transition_age = std::numeric_limits<double>::infinity();
};

struct UvlmProblem {
  std::vector<SurfaceSetup> surfaces;
  /// Motion of the body (aircraft) frame: moments are taken about a point of
  /// it, and its velocity sets the relative wind of the coefficients.
  kinematics::BodyMotion motion;
  FluidProperties fluid;
  TimeStepping time;
  WakeSettings wake;
  Vec3 moment_point_body;  ///< m, moments are taken about this body-fixed point
  /// How each step's influence-matrix system is solved (to round-off either way).
  LinearSolveSettings linear_solve;
};

/// The load on one spanwise strip (the panels of one column).
struct StripLoad {
  Vec3 quarter_chord_point;  ///< m, inertial: mid-span point of the strip's quarter-chord line
  double width = 0.0;        ///< m, spanwise width of the strip
  double chord = 0.0;        ///< m
  Vec3 force;                ///< N, inertial frame
};

struct SurfaceLoads {
  Vec3 force;   ///< N, inertial frame
  Vec3 moment;  ///< N m, inertial frame, about the moment point
  std::vector<StripLoad> strips;
};

struct StepLoads {
  double time = 0.0;  ///< s
  Vec3 force;         ///< N, inertial frame, all surfaces
  Vec3 moment;        ///< N m, inertial frame, about the moment point
  Vec3 moment_point;  ///< m, inertial position of the moment point
  std::vector<SurfaceLoads> surfaces;
};

class UvlmSolver {
 public:
  UvlmSolver(UvlmProblem problem, const backends::Backend& backend);

  /// Number of steps of the whole run: (end - start) / dt rounded up, or to
  /// the nearest whole number when within 1e-4 of it.
  long total_steps() const { return total_steps_; }
  long steps_done() const { return steps_done_; }
  double time() const;
  /// State of the body frame at the last step.
  const kinematics::BodyState& body_state() const { return body_state_; }
  /// State of surface s's own frame at the last step.
  const kinematics::BodyState& surface_state(std::size_t surface) const {
    return surface_states_[surface];
  }
  const UvlmProblem& problem() const { return problem_; }
  const std::vector<BoundSurface>& surfaces() const { return surfaces_; }
  const std::vector<Wake>& wakes() const { return wakes_; }
  /// Bound ring circulations of surface s after the last step, m^2/s.
  const std::vector<double>& circulation(std::size_t surface) const {
    return circulation_[surface];
  }

  /// Advances one time step.
  void advance();
  /// Number of vortex segments the lattices and wakes are made of now (edges
  /// with non-zero net circulation): the source count of the wake-velocity and
  /// loads sums (the right-hand side's sees only the known wake).
  std::size_t vortex_segment_count() const;
  /// Loads of the last step.
  const StepLoads& loads() const { return loads_; }
  /// Surfaces and wakes at the last step, for output.
  std::vector<LatticeSnapshot> snapshot() const;
  /// Wall-clock seconds spent in each stage of advance(), summed over all
  /// steps done (the constructor's placement excluded).
  const UvlmStageTimes& stage_times() const { return stage_times_; }
  /// Target–segment interactions asked of the back-end, summed over the steps done.
  const BiotSavartWork& biot_savart_work() const { return biot_savart_work_; }
  /// Target–segment interactions of the last step alone (set by the wake's size).
  const BiotSavartWork& last_step_biot_savart_work() const { return last_step_biot_savart_work_; }
  /// Factorisations, refinement iterations and residuals of the linear solves so far.
  const LinearSolveStatistics& linear_solve_statistics() const {
    return problem_.linear_solve.method == LinearSolveMethod::backend_lu
               ? backend_solve_statistics_
               : linear_solver_.statistics();
  }

 private:
  void solve_circulation();
  void compute_loads();
  void convect_wakes();
  /// Who looks at the segments: the interaction core (VortexCoreSettings::
  /// interaction_radius) floors the cores of the other kind of lattice.
  enum class Observer { any, surface, wake };
  /// Replaces `segments` with every vortex segment of the bound lattices and
  /// wakes (after the solve). Seen from the surfaces, the wake segments behind
  /// the buffer rows take at least the interaction core; seen from the wake,
  /// the bound segments do.
  void all_segments(Observer observer, std::vector<backends::VortexSegment>& segments) const;
  /// Replaces `segments` with the segments of the wakes without their buffer
  /// rows (known before the solve), as seen from the surfaces' collocation points.
  void known_wake_segments(std::vector<backends::VortexSegment>& segments) const;
  double wake_core_radius(double circulation, double age) const;

  UvlmProblem problem_;
  const backends::Backend& backend_;
  long total_steps_ = 0;
  long steps_done_ = 0;
  void place_surfaces();

  kinematics::BodyState body_state_;
  std::vector<kinematics::BodyState> surface_states_;
  std::vector<BoundSurface> surfaces_;
  std::vector<Wake> wakes_;
  std::vector<std::vector<double>> circulation_;
  std::vector<std::vector<double>> previous_circulation_;
  StepLoads loads_;

  // Kept between steps: the factorisation, the last solution (the next
  // refinement's starting guess) and the matrices' storage.
  RefinedLuSolver linear_solver_;
  LinearSolveStatistics backend_solve_statistics_;  // LinearSolveMethod::backend_lu
  Eigen::VectorXd solution_;
  InfluenceMatrix influence_;
  std::vector<double> buffer_influence_;  // assemble_influence_system's Kutta block
  // The segment list of each Biot–Savart call, its storage kept between
  // calls: a fresh list of some 1e5 segments (6 MB) three times a step cost
  // more in page faults than in filling it.
  std::vector<backends::VortexSegment> segments_;
  UvlmStageTimes stage_times_;
  BiotSavartWork biot_savart_work_;
  BiotSavartWork last_step_biot_savart_work_;
  StageStopwatch stopwatch_;
};

}  // namespace rotornoise::aero
