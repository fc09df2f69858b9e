#pragma once
/// Runs a vortex-lattice case end to end: builds the solver from a case
/// definition, marches in time and writes the results folder
/// (loads.csv, sectional_loads.csv, geometry.pvd + vtk/*.vtp, summary.json).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rotornoise/aero/uvlm_solver.hpp"
#include "rotornoise/io/case_definition.hpp"

namespace rotornoise::io {

struct RunOptions {
  std::filesystem::path output_directory;
  bool force = false;                            ///< replace an existing output folder
  std::optional<backends::BackendKind> backend;  ///< overrides the case file's choice
  /// Biot–Savart over this many GPUs through NCCL (multi_gpu_backend.hpp);
  /// needs the cuda back-end. Unset: the cuda back-end's one GPU, no NCCL.
  std::optional<int> gpus;
  bool show_progress = false;  ///< progress line on stdout
};

struct RunSummary {
  std::filesystem::path output_directory;  ///< absolute path of the results folder
  std::string backend;                     ///< description of the back-end used
  long steps = 0;
  double wall_time = 0.0;   ///< s
  double final_time = 0.0;  ///< s, simulated
  double final_CL = 0.0;    ///< NaN without a reference speed (a hovering rotor)
  double final_CDi = 0.0;   ///< NaN likewise
  /// Per rotor: name, CT and CQ at the last step.
  struct RotorCoefficients {
    std::string name;
    double CT = 0.0;
    double CQ = 0.0;
  };
  std::vector<RotorCoefficients> rotors;
  /// Per observer, with [metrics]: the key noise numbers of its p'(t).
  struct ObserverNoise {
    std::string name;
    double oaspl_max = 0.0;       ///< dB, largest record
    double la_max = 0.0;          ///< dBA
    double sel = 0.0;             ///< dBA
    std::optional<double> epnl;   ///< EPNdB; none below 22.4 kHz sampling
    std::optional<double> limit;  ///< EPNdB, with a certification procedure
    /// The record holds the whole 10 dB-down interval of the A-weighted level
    /// (SEL) and of PNLT (EPNL); when not, that level is a lower bound.
    bool sel_interval_complete = true;
    bool epnl_interval_complete = true;
  };
  std::vector<ObserverNoise> noise;
};

/// The vortex-lattice problem of a case: one surface per [[surface]], one per
/// blade of each [[rotor]] (named "<rotor>/blade<k>", after the surfaces).
aero::UvlmProblem make_uvlm_problem(const CaseDefinition& definition);

/// Runs the case. Results are written to a staging folder and moved into
/// place only when the whole run succeeded: a failed run leaves nothing.
RunSummary run_uvlm_case(const CaseDefinition& definition, const RunOptions& options);

}  // namespace rotornoise::io
