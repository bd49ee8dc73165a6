// `buoysim figures --paper`: the paper's figures and tables regenerated in one command.
// Runs the sweeps of Fig. 6, 7 and 8 and the three Table 1 scenes together on a thread
// pool, then writes into the output folder:
//   fig6_profiles     rope profiles for currents 0.15-1.5 m/s at H = 1 m (Fig. 6)
//   fig7_current      top tension statistics against current, H = 1 m (Fig. 7)
//   fig8_waveheight   top tension statistics against wave height, U = 1 m/s (Fig. 8)
//   table1, table2    ours against the paper's Tables 1 and 2 (.md and .csv)
// and each run's outputs under <sweep>/runs/<id>/ and table1/<scene>/. With a scenePath the
// same figures and tables are drawn for that system.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "study/run_control.hpp"

namespace buoysim::study {

struct PaperFiguresOptions {
  std::filesystem::path scenesDir = "scenes";  // holds the sweep files and Table 1 scenes
  // The system to run instead of the paper's scenes (e.g. scenes/paper_identified.yaml):
  // the sweeps run on it, and the Table 1 cases are it at their wave height and current.
  std::string scenePath;
  std::filesystem::path outputDir = "output/paper_figures";
  unsigned threads = 0;                        // 0: all cores
  std::vector<std::string> overrides;          // --set, applied to every scene
  int irregularSeeds = 5;  // Table 1's "ours, irregular": JONSWAP runs per case (0 = none)
  RunControl control;  // the front end's stop and progress sink for the runs
};

struct PaperFiguresResult {
  std::vector<std::filesystem::path> images;
  std::vector<std::filesystem::path> tables;  // the comparison tables (Markdown, CSV)
  std::size_t runCount = 0;
  std::size_t failedRuns = 0;
};

PaperFiguresResult writePaperFigures(const PaperFiguresOptions& options);

}  // namespace buoysim::study
