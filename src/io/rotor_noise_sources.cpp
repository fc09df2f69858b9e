#include "rotornoise/io/rotor_noise_sources.hpp"

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "rotornoise/geometry/airfoil_section.hpp"
#include "rotornoise/geometry/blade_surface.hpp"

namespace rotornoise::io {
namespace {

// Section area over c^2 of a station: its coordinate file's, else that of
// the NACA 4-digit thickness of its t/c.
double area_factor(const geometry::BladeStation& station) {
  return station.section ? station.section->area()
                         : naca_section_area_factor * station.thickness_ratio;
}

// Section area over c^2 at r/R, linear between the blade stations.
double area_factor(const geometry::BladeDefinition& blade, double r_over_radius) {
  const auto& stations = blade.stations;
  if (r_over_radius <= stations.front().r_over_radius) {
    return area_factor(stations.front());
  }
  for (std::size_t k = 1; k < stations.size(); ++k) {
    if (r_over_radius <= stations[k].r_over_radius) {
      const double weight = (r_over_radius - stations[k - 1].r_over_radius) /
                            (stations[k].r_over_radius - stations[k - 1].r_over_radius);
      return area_factor(stations[k - 1]) +
             weight * (area_factor(stations[k]) - area_factor(stations[k - 1]));
    }
  }
  return area_factor(stations.back());
}

}  // namespace

RotorNoiseSources::RotorNoiseSources(const CaseDefinition& definition,
                                     const aero::UvlmSolver& solver) {
  std::size_t surface = definition.surfaces.size();  // rotor blades follow the wings
  for (const RotorPlacement& rotor : definition.rotors) {
    const auto motion = std::make_shared<const kinematics::RotorMotionDefinition>(rotor.motion);
    const double side = kinematics::blade_side(rotor.motion.direction);
    for (int blade = 0; blade < rotor.motion.blade_count; ++blade, ++surface) {
      blades_.emplace_back(definition.motion, motion, blade);
      if (surface >= solver.surfaces().size()) {
        throw std::invalid_argument("RotorNoiseSources: the solver does not match the case");
      }
      const aero::BoundSurface& lattice = solver.surfaces()[surface];
      const auto& nodes = lattice.local().panel_nodes;
      for (int strip = 0; strip < lattice.columns(); ++strip) {
        // Strip geometry in the blade frame (y = +-r): radius, chord, width.
        const Vec3 leading =
            0.5 * (nodes[lattice.node_index(0, strip)] + nodes[lattice.node_index(0, strip + 1)]);
        const Vec3 trailing = 0.5 * (nodes[lattice.node_index(lattice.rows(), strip)] +
                                     nodes[lattice.node_index(lattice.rows(), strip + 1)]);
        const double radius = std::abs(leading.y);
        const double chord = norm(trailing - leading);
        const double width = std::abs(nodes[lattice.node_index(0, strip + 1)].y -
                                      nodes[lattice.node_index(0, strip)].y);
        const double area = area_factor(rotor.blade, radius / rotor.blade.radius);
        std::ostringstream name;
        name << rotor.name << " blade " << blade << " strip " << strip << " (r = " << radius
             << " m)";
        elements_.push_back({surface, static_cast<std::size_t>(strip), area * chord * chord * width,
                             name.str(), blades_.size() - 1,
                             geometry::blade_section_area_centroid(rotor.blade, side,
                                                                   radius / rotor.blade.radius)});
      }
    }
  }
}

void RotorNoiseSources::record(const aero::UvlmSolver& solver) {
  times_.push_back(solver.time());
  std::vector<kinematics::BodyState> frames;
  for (const kinematics::RotorBladeKinematics& blade : blades_) {
    frames.push_back(blade.state(solver.time()));
  }
  for (const Element& element : elements_) {
    const aero::StripLoad& strip = solver.loads().surfaces[element.surface].strips[element.strip];
    positions_.push_back(strip.quarter_chord_point);
    centroid_positions_.push_back(frames[element.blade].point_to_inertial(element.centroid_blade));
    loads_.push_back(-strip.force);  // the blade pushes the fluid the other way
  }
}

acoustics::CompactSourceHistory RotorNoiseSources::samples(const std::vector<Vec3>& positions,
                                                           bool with_loads,
                                                           const std::string& name_suffix) const {
  std::vector<std::string> names;
  for (const Element& element : elements_) {
    names.push_back(element.name + name_suffix);
  }
  acoustics::CompactSourceHistory recorded(times_, elements_.size(), names);
  for (std::size_t k = 0; k < times_.size(); ++k) {
    for (std::size_t e = 0; e < elements_.size(); ++e) {
      acoustics::CompactSourceState& state = recorded.state(k, e);
      state.position = positions[k * elements_.size() + e];
      state.load = with_loads ? loads_[k * elements_.size() + e] : Vec3{};
      state.volume = elements_[e].volume;
    }
  }
  return recorded;
}

acoustics::CompactSourceHistory RotorNoiseSources::extended(
    acoustics::CompactSourceHistory recorded) const {
  return extension_ ? acoustics::extend_by_last_period(recorded, *extension_) : recorded;
}

acoustics::CompactSourceHistory RotorNoiseSources::history() const {
  acoustics::CompactSourceHistory history = extended(samples(positions_, true, ""));
  acoustics::differentiate_in_source_time(history, acoustics::HistoryEnds::one_sided);
  return history;
}

acoustics::CompactSourceHistory RotorNoiseSources::thickness_history() const {
  acoustics::CompactSourceHistory history =
      extended(samples(centroid_positions_, false, " thickness"));
  acoustics::differentiate_in_source_time(history, acoustics::HistoryEnds::one_sided);
  return history;
}

acoustics::PeriodicityMismatch RotorNoiseSources::periodicity_mismatch() const {
  if (!extension_) {
    throw std::logic_error("RotorNoiseSources::periodicity_mismatch: no extension was asked for");
  }
  return acoustics::periodicity_mismatch(samples(positions_, true, ""), *extension_);
}

}  // namespace rotornoise::io
