#pragma once
// Runs a case text through `rotornoise run` on the reference back-end and
// returns what a test reads back: p'(t) of every observer (the case must ask
// for pressure_format = "npy", which keeps every bit) and summary.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "rotornoise/io/case_file.hpp"
#include "rotornoise/io/npy_file.hpp"
#include "rotornoise/io/uvlm_run.hpp"

namespace rotornoise::test_support {

struct RunPressures {
  io::NpyArray pressures;  ///< (observers, samples, 4): t, thickness, loading, total
  std::string summary;     ///< summary.json
};

/// The run of `text`, written to (and removed from) TempDir()/folder.
inline RunPressures run_case_pressures(const std::string& text, const std::string& folder) {
  const io::CaseDefinition definition = io::parse_case(text, folder + ".toml");
  io::RunOptions options;
  options.output_directory = std::filesystem::path(::testing::TempDir()) / folder;
  options.force = true;
  options.backend = backends::BackendKind::reference;
  io::run_uvlm_case(definition, options);
  RunPressures result{io::read_npy(options.output_directory / "observer_pressures.npy"), ""};
  std::ifstream summary(options.output_directory / "summary.json");
  result.summary.assign(std::istreambuf_iterator<char>(summary), {});
  std::filesystem::remove_all(options.output_directory);
  return result;
}

}  // namespace rotornoise::test_support
