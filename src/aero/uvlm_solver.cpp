#include "rotornoise/aero/uvlm_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rotornoise/aero/vortex_core_growth.hpp"
#include "rotornoise/core/error.hpp"

namespace rotornoise::aero {
namespace {

std::span<const Vec3> trailing_edge_ring_nodes(const BoundSurface& surface) {
  const std::span<const Vec3> ring_nodes = surface.inertial().ring_nodes;
  return ring_nodes.subspan(surface.node_index(surface.rows(), 0),
                            static_cast<std::size_t>(surface.columns() + 1));
}

backends::VortexRing ring_from_grid(std::span<const Vec3> nodes, int columns, int i, int j,
                                    double core_radius) {
  const auto node = [&](int row, int column) {
    return nodes[static_cast<std::size_t>(row * (columns + 1) + column)];
  };
  return {{node(i, j), node(i, j + 1), node(i + 1, j + 1), node(i + 1, j)}, core_radius};
}

}  // namespace

UvlmSolver::UvlmSolver(UvlmProblem problem, const backends::Backend& backend)
    : problem_(std::move(problem)),
      backend_(backend),
      total_steps_(step_count(problem_.time)),
      linear_solver_(problem_.linear_solve) {
  if (problem_.surfaces.empty()) {
    throw std::invalid_argument("UvlmSolver: at least one lifting surface is needed");
  }
  for (const SurfaceSetup& setup : problem_.surfaces) {
    if (!setup.kinematics) {
      throw std::invalid_argument("UvlmSolver: surface '" + setup.name + "' has no kinematics");
    }
    surfaces_.emplace_back(setup.name, setup.mesh_surface);
    wakes_.emplace_back(surfaces_.back().columns());
    circulation_.emplace_back(static_cast<std::size_t>(surfaces_.back().panel_count()), 0.0);
  }
  surface_states_.resize(surfaces_.size());
  place_surfaces();
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    // The trailing edge at the start time: the far end of the first buffer ring.
    wakes_[s].shed(trailing_edge_ring_nodes(surfaces_[s]));
  }
  previous_circulation_ = circulation_;
  loads_.time = problem_.time.start_time;
}

double UvlmSolver::time() const {
  return problem_.time.start_time + static_cast<double>(steps_done_) * problem_.time.time_step;
}

void UvlmSolver::advance() {
  // Each stage ends with a lap of the stopwatch (UvlmStageTimes), so the
  // stages add up to the whole step.
  stopwatch_.restart();
  last_step_biot_savart_work_ = {};
  // The wake moves from t_{n-1} to t_n with the velocities of the state at t_{n-1}.
  convect_wakes();
  ++steps_done_;
  place_surfaces();
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    wakes_[s].shed(trailing_edge_ring_nodes(surfaces_[s]));
  }
  stopwatch_.lap(stage_times_.surfaces_and_shedding);
  solve_circulation();
  compute_loads();
  biot_savart_work_ += last_step_biot_savart_work_;
}

void UvlmSolver::place_surfaces() {
  body_state_ = problem_.motion.state(time());
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    surface_states_[s] = problem_.surfaces[s].kinematics->state(time());
    surfaces_[s].place(surface_states_[s]);
  }
}

double UvlmSolver::wake_core_radius(double circulation, double age) const {
  return vortex_core_radius(problem_.wake.core, circulation, age,
                            problem_.fluid.kinematic_viscosity);
}

std::size_t UvlmSolver::vortex_segment_count() const {
  std::vector<backends::VortexSegment> segments;
  all_segments(Observer::any, segments);
  return segments.size();
}

void UvlmSolver::all_segments(Observer observer,
                              std::vector<backends::VortexSegment>& segments) const {
  // Surface-wake interaction core (docs/theory.md): a floor on the cores of
  // the lattice that the observer is not part of. The buffer row (wake ring
  // row 0) belongs to the bound lattice here: the solve ties it to the
  // trailing-edge panels with the bound core.
  const double interaction = problem_.wake.core.interaction_radius;
  const double bound_floor = observer == Observer::wake ? interaction : 0.0;
  const double wake_floor = observer == Observer::surface ? interaction : 0.0;
  segments.clear();
  std::vector<Vec3> nodes;
  std::vector<double> circulation;
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    const BoundSurface& surface = surfaces_[s];
    const Wake& wake = wakes_[s];
    // One lattice from the leading edge to the end of the wake: wake node row
    // 0 coincides with the bound rings' trailing edge, so the Kutta condition
    // shows as a zero net circulation on that edge.
    const std::span<const Vec3> ring_nodes = surface.inertial().ring_nodes;
    nodes.assign(ring_nodes.begin(), ring_nodes.end());
    const std::span<const Vec3> wake_nodes = wake.nodes();
    nodes.insert(nodes.end(), wake_nodes.begin() + surface.columns() + 1, wake_nodes.end());
    circulation.assign(circulation_[s].begin(), circulation_[s].end());
    const std::span<const double> wake_rings = wake.ring_circulation();
    circulation.insert(circulation.end(), wake_rings.begin(), wake_rings.end());
    const RingGrid grid{surface.rows() + wake.ring_rows(), surface.columns(), nodes, circulation};
    append_lattice_segments(
        grid,
        [&](EdgeDirection direction, int row, double net) {
          if (row < surface.rows()) {
            return std::max(problem_.wake.core.bound_radius, bound_floor);
          }
          const int wake_row = row - surface.rows();
          const double core = wake_core_radius(net, wake.segment_age(direction, wake_row));
          // Spanwise edges on node row 0 coincide with the trailing edge (net 0);
          // ring row 0 is the buffer: its edges keep their own core.
          const bool buffer = wake_row == 0;
          return buffer ? core : std::max(core, wake_floor);
        },
        segments);
  }
}

void UvlmSolver::known_wake_segments(std::vector<backends::VortexSegment>& segments) const {
  segments.clear();
  for (const Wake& wake : wakes_) {
    append_lattice_segments(
        wake.grid(1),
        [&](EdgeDirection direction, int row, double net) {
          return std::max(wake_core_radius(net, wake.segment_age(direction, row + 1)),
                          problem_.wake.core.interaction_radius);
        },
        segments);
  }
}

void UvlmSolver::solve_circulation() {
  std::vector<Vec3> collocation;
  std::vector<Vec3> collocation_velocity;  // of the surface point itself, inertial
  std::vector<Vec3> normals;
  std::vector<backends::VortexRing> bound_rings;
  std::vector<backends::VortexRing> buffer_rings;
  std::vector<std::size_t> buffer_column;  // unknown that each buffer ring copies (Kutta)
  for (std::size_t s = 0, offset = 0; s < surfaces_.size(); ++s) {
    const BoundSurface& surface = surfaces_[s];
    const RingGeometry& geometry = surface.inertial();
    collocation.insert(collocation.end(), geometry.collocation.begin(), geometry.collocation.end());
    for (const Vec3& point : geometry.collocation) {
      collocation_velocity.push_back(surface_states_[s].velocity_of_point(point));
    }
    normals.insert(normals.end(), geometry.normals.begin(), geometry.normals.end());
    for (int i = 0; i < surface.rows(); ++i) {
      for (int j = 0; j < surface.columns(); ++j) {
        bound_rings.push_back(ring_from_grid(geometry.ring_nodes, surface.columns(), i, j,
                                             problem_.wake.core.bound_radius));
      }
    }
    for (int j = 0; j < surface.columns(); ++j) {
      // The buffer ring takes the bound core: its leading side must cancel the
      // trailing side of the trailing-edge ring exactly (Kutta condition). A
      // wake core there would leave a spurious vortex at the trailing edge.
      buffer_rings.push_back(ring_from_grid(wakes_[s].nodes(), surface.columns(), 0, j,
                                            problem_.wake.core.bound_radius));
      buffer_column.push_back(offset + surface.panel_index(surface.rows() - 1, j));
    }
    offset += static_cast<std::size_t>(surface.panel_count());
  }
  const std::size_t unknowns = collocation.size();
  const auto rows = static_cast<Eigen::Index>(unknowns);
  const bool backend_solve = problem_.linear_solve.method == LinearSolveMethod::backend_lu;

  // Katz & Plotkin §13.12: sum_j a_ij Gamma_j = -(U_kinematic + u_wake) . n_i,
  // with the buffer rings' influence added to their trailing-edge panels' columns.
  // backend_lu leaves the matrix to the back-end (its time is then the linear solve's).
  backends::InfluenceSystem system{
      collocation, normals, bound_rings, buffer_rings, buffer_column, problem_.wake.core.model, {}};
  if (!backend_solve) {
    influence_.resize(rows, rows);
    backends::assemble_influence_system(backend_, system, {influence_.data(), unknowns * unknowns},
                                        buffer_influence_);
  }
  stopwatch_.lap(stage_times_.influence_matrix);

  known_wake_segments(segments_);
  stopwatch_.lap(stage_times_.segment_assembly);
  std::vector<Vec3> wake_velocity(unknowns);
  backend_.induced_velocities(collocation, segments_, problem_.wake.core.model, wake_velocity);
  last_step_biot_savart_work_.wake_right_hand_side = collocation.size() * segments_.size();
  Eigen::VectorXd right_hand_side(rows);
  for (std::size_t i = 0; i < unknowns; ++i) {
    // Velocity of the air relative to the moving collocation point.
    const Vec3 relative_flow =
        problem_.fluid.freestream_inertial - collocation_velocity[i] + wake_velocity[i];
    right_hand_side[static_cast<Eigen::Index>(i)] = -dot(relative_flow, normals[i]);
  }
  stopwatch_.lap(stage_times_.wake_right_hand_side);

  if (backend_solve) {
    solution_.resize(rows);
    system.right_hand_side = {right_hand_side.data(), unknowns};
    backend_solve_statistics_.count_factorised_solve(
        backend_.solve_influence_system(system, {solution_.data(), unknowns}));
  } else {
    // The previous step's solution is the refinement's starting guess.
    linear_solver_.solve(influence_, right_hand_side, solution_);
  }
  if (!solution_.allFinite()) {
    throw SolverError("vortex-lattice system has no finite solution at t = " +
                      std::to_string(time()) + " s (singular influence matrix?)");
  }

  previous_circulation_ = circulation_;
  for (std::size_t s = 0, offset = 0; s < surfaces_.size(); ++s) {
    std::vector<double>& circulation = circulation_[s];
    for (std::size_t k = 0; k < circulation.size(); ++k) {
      circulation[k] = solution_[static_cast<Eigen::Index>(offset + k)];
    }
    const BoundSurface& surface = surfaces_[s];
    const auto trailing_row = std::span<const double>(circulation)
                                  .subspan(surface.panel_index(surface.rows() - 1, 0),
                                           static_cast<std::size_t>(surface.columns()));
    wakes_[s].set_buffer_circulation(trailing_row);
    offset += circulation.size();
  }
  stopwatch_.lap(stage_times_.linear_solve);
}

void UvlmSolver::compute_loads() {
  all_segments(Observer::surface, segments_);
  stopwatch_.lap(stage_times_.segment_assembly);
  const double density = problem_.fluid.density;
  const double time_step = problem_.time.time_step;
  loads_ = {};
  loads_.time = time();
  loads_.moment_point = body_state_.point_to_inertial(problem_.moment_point_body);

  // Kutta–Joukowski on each bound segment: F = rho Gamma_net (V x l), with V
  // the air velocity relative to the segment at its midpoint, induced by all
  // vortices (Simpson, Palacios & Murua 2013; it carries the induced drag).
  // The trailing-edge segment carries no net circulation and is left out;
  // a chordwise segment between two strips gives each half of its force.
  // The midpoints of every surface go to the back-end in one call, so that
  // the loads' segment list is copied to a device (or made into a tree) once,
  // not once a surface.
  std::vector<backends::VortexSegment> force_segments;
  std::vector<std::pair<int, int>> segment_strips;
  std::vector<std::size_t> surface_first_segment;
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    surface_first_segment.push_back(force_segments.size());
    const BoundSurface& surface = surfaces_[s];
    const RingGeometry& geometry = surface.inertial();
    const std::vector<double>& gamma = circulation_[s];
    const int rows = surface.rows();
    const int columns = surface.columns();
    const auto gamma_at = [&](int i, int j) {
      return (i < 0 || i >= rows || j < 0 || j >= columns) ? 0.0 : gamma[surface.panel_index(i, j)];
    };
    const auto ring_node = [&](int i, int j) {
      return geometry.ring_nodes[surface.node_index(i, j)];
    };
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < columns; ++j) {
        force_segments.push_back(
            {ring_node(i, j), ring_node(i, j + 1), gamma_at(i, j) - gamma_at(i - 1, j), 0.0});
        segment_strips.emplace_back(j, j);
      }
      for (int j = 0; j <= columns; ++j) {
        force_segments.push_back(
            {ring_node(i, j), ring_node(i + 1, j), gamma_at(i, j - 1) - gamma_at(i, j), 0.0});
        segment_strips.emplace_back(std::max(j - 1, 0), std::min(j, columns - 1));
      }
    }
  }
  surface_first_segment.push_back(force_segments.size());
  std::vector<Vec3> midpoints(force_segments.size());
  for (std::size_t k = 0; k < force_segments.size(); ++k) {
    midpoints[k] = 0.5 * (force_segments[k].start + force_segments[k].end);
  }
  std::vector<Vec3> induced(midpoints.size());
  backend_.induced_velocities(midpoints, segments_, problem_.wake.core.model, induced);
  last_step_biot_savart_work_.loads = midpoints.size() * segments_.size();

  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    const BoundSurface& surface = surfaces_[s];
    const RingGeometry& geometry = surface.inertial();
    const std::vector<double>& gamma = circulation_[s];
    const std::vector<double>& gamma_before = previous_circulation_[s];
    const int rows = surface.rows();
    const int columns = surface.columns();

    SurfaceLoads surface_loads;
    surface_loads.strips.resize(static_cast<std::size_t>(columns));
    const auto add_force = [&](int strip, const Vec3& force, const Vec3& point) {
      surface_loads.strips[static_cast<std::size_t>(strip)].force += force;
      surface_loads.force += force;
      surface_loads.moment += cross(point - loads_.moment_point, force);
    };
    for (std::size_t k = surface_first_segment[s]; k < surface_first_segment[s + 1]; ++k) {
      const backends::VortexSegment& segment = force_segments[k];
      const Vec3 relative_flow = problem_.fluid.freestream_inertial -
                                 surface_states_[s].velocity_of_point(midpoints[k]) + induced[k];
      const Vec3 force =
          density * segment.circulation * cross(relative_flow, segment.end - segment.start);
      const auto [first, second] = segment_strips[k];
      if (first == second) {
        add_force(first, force, midpoints[k]);
      } else {
        add_force(first, 0.5 * force, midpoints[k]);
        add_force(second, 0.5 * force, midpoints[k]);
      }
    }
    // Unsteady term of the Bernoulli equation: rho dGamma/dt A n per panel
    // (Katz & Plotkin §13.12), first-order backward difference in time.
    for (int i = 0; i < rows; ++i) {
      for (int j = 0; j < columns; ++j) {
        const std::size_t p = surface.panel_index(i, j);
        const double rate = (gamma[p] - gamma_before[p]) / time_step;
        add_force(j, density * rate * surface.areas()[p] * geometry.normals[p],
                  geometry.centroids[p]);
      }
    }
    for (int j = 0; j < columns; ++j) {
      const auto panel_node = [&](int i, int column) {
        return geometry.panel_nodes[surface.node_index(i, column)];
      };
      const Vec3 leading = 0.5 * (panel_node(0, j) + panel_node(0, j + 1));
      const Vec3 trailing = 0.5 * (panel_node(rows, j) + panel_node(rows, j + 1));
      StripLoad& strip = surface_loads.strips[static_cast<std::size_t>(j)];
      strip.quarter_chord_point = leading + 0.25 * (trailing - leading);
      strip.chord = norm(trailing - leading);
      const Vec3 quarter_left = panel_node(0, j) + 0.25 * (panel_node(rows, j) - panel_node(0, j));
      const Vec3 quarter_right =
          panel_node(0, j + 1) + 0.25 * (panel_node(rows, j + 1) - panel_node(0, j + 1));
      strip.width = norm(quarter_right - quarter_left);
    }
    loads_.force += surface_loads.force;
    loads_.moment += surface_loads.moment;
    loads_.surfaces.push_back(std::move(surface_loads));
  }
  stopwatch_.lap(stage_times_.loads);
}

void UvlmSolver::convect_wakes() {
  const bool free = problem_.wake.model == WakeModel::free;
  if (free) {
    all_segments(Observer::wake, segments_);
    stopwatch_.lap(stage_times_.segment_assembly);
  }
  std::vector<Vec3> targets;
  for (const Wake& wake : wakes_) {
    targets.insert(targets.end(), wake.nodes().begin(), wake.nodes().end());
  }
  std::vector<Vec3> velocities(targets.size(), Vec3{});
  if (free) {
    backend_.induced_velocities(targets, segments_, problem_.wake.core.model, velocities);
    last_step_biot_savart_work_.wake_velocity = targets.size() * segments_.size();
  }
  for (Vec3& velocity : velocities) {
    velocity += problem_.fluid.freestream_inertial;
  }
  stopwatch_.lap(stage_times_.wake_velocity);
  std::size_t offset = 0;
  for (std::size_t s = 0; s < wakes_.size(); ++s) {
    Wake& wake = wakes_[s];
    const std::size_t count = wake.nodes().size();
    wake.convect(std::span<const Vec3>(velocities).subspan(offset, count), problem_.time.time_step,
                 problem_.wake.integration);
    wake.cut_off(std::min(problem_.wake.cutoff_age, problem_.surfaces[s].wake_cutoff_age));
    if (problem_.wake.far_wake == FarWakeModel::contours && wake.peak_buffer_circulation() > 0.0) {
      wake.convert_to_contours(
          std::min(problem_.wake.contour_transition_age,
                   problem_.surfaces[s].contour_transition_age),
          0.01 * problem_.wake.contour_increment_percent * wake.peak_buffer_circulation());
    }
    offset += count;
  }
  stopwatch_.lap(stage_times_.wake_update);
}

std::vector<LatticeSnapshot> UvlmSolver::snapshot() const {
  std::vector<LatticeSnapshot> lattices;
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    const BoundSurface& surface = surfaces_[s];
    lattices.push_back({surface.name(), LatticeKind::surface, surface.rows(), surface.columns(),
                        surface.inertial().panel_nodes, circulation_[s],
                        std::vector<double>(circulation_[s].size(), 0.0)});
    const Wake& wake = wakes_[s];
    LatticeSnapshot wake_lattice{surface.name() + "/wake",
                                 LatticeKind::wake,
                                 wake.ring_rows(),
                                 wake.columns(),
                                 {wake.nodes().begin(), wake.nodes().end()},
                                 {wake.ring_circulation().begin(), wake.ring_circulation().end()},
                                 {}};
    for (int i = 0; i < wake.ring_rows(); ++i) {
      const double age = wake.segment_age(EdgeDirection::chordwise, i);
      wake_lattice.age.insert(wake_lattice.age.end(), static_cast<std::size_t>(wake.columns()),
                              age);
    }
    lattices.push_back(std::move(wake_lattice));
  }
  return lattices;
}

}  // namespace rotornoise::aero
