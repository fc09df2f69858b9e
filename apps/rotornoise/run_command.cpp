// Argument parsing for `rotornoise run`; the work is io::run_uvlm_case.
#include "run_command.hpp"

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "backend_option.hpp"
#include "rotornoise/core/progress_line.hpp"
#include "rotornoise/io/case_file.hpp"
#include "rotornoise/io/uvlm_run.hpp"

namespace {

struct RunArguments {
  std::string case_path;
  std::string output;
  std::string backend;
  int gpus = 0;  // 0: not given
  bool force = false;
};

void run(const RunArguments& arguments) {
  using namespace rotornoise;
  io::RunOptions options;
  options.output_directory = arguments.output;
  options.force = arguments.force;
  options.show_progress = ProgressLine::stdout_is_terminal();
  options.backend = parse_backend_option(arguments.backend);
  if (arguments.gpus != 0) {
    options.gpus = arguments.gpus;
  }
  const io::CaseDefinition definition = io::load_case_file(arguments.case_path);
  const io::RunSummary summary = io::run_uvlm_case(definition, options);
  std::cout << "rotornoise: " << summary.steps << " steps to t = " << summary.final_time << " s in "
            << summary.wall_time << " s wall time on " << summary.backend << "\n";
  if (std::isfinite(summary.final_CL)) {
    std::cout << "final CL = " << summary.final_CL << ", CDi = " << summary.final_CDi << "\n";
  }
  for (const io::RunSummary::RotorCoefficients& rotor : summary.rotors) {
    std::cout << "rotor " << rotor.name << ": final CT = " << rotor.CT << ", CQ = " << rotor.CQ
              << "\n";
  }
  for (const io::RunSummary::ObserverNoise& observer : summary.noise) {
    std::cout << "observer " << observer.name << ": OASPL max " << observer.oaspl_max
              << " dB, LAmax " << observer.la_max << " dBA, SEL " << observer.sel << " dBA";
    if (observer.epnl) {
      std::cout << ", EPNL " << *observer.epnl << " EPNdB";
      if (observer.limit) {
        std::cout << " (limit " << *observer.limit << ", margin "
                  << *observer.epnl - *observer.limit << ")";
      }
    } else {
      std::cout << ", EPNL not available (needs 22.4 kHz sampling)";
    }
    std::cout << "\n";
    // epnl_interval_complete stays true without an EPNL.
    if (!observer.sel_interval_complete || !observer.epnl_interval_complete) {
      std::cerr << "warning: observer " << observer.name
                << ": the level is within 10 dB of its maximum at an end of the record, so"
                   " the 10 dB-down interval is cut short and SEL"
                << (observer.epnl ? " / EPNL" : "")
                << " are lower bounds; lengthen the observer's window (start, end)\n";
    }
  }
  std::cout << "results in " << summary.output_directory.string() << "\n";
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto arguments = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand("run", "Run a case file and write its results folder");
  command->add_option("CASE", arguments->case_path, "Case file (TOML), see docs/case-format.md")
      ->required();
  command->add_option("--out,-o", arguments->output, "Results folder (written atomically)")
      ->required();
  command->add_flag("--force", arguments->force, "Replace the results folder if it exists");
  add_backend_option(*command, arguments->backend);
  command
      ->add_option("--gpus", arguments->gpus,
                   "Sum Biot-Savart over this many GPUs through NCCL (cuda back-end; 1 runs "
                   "the NCCL path on one GPU)")
      ->check(CLI::PositiveNumber);
  command->callback([arguments] { run(*arguments); });
}
