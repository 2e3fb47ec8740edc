// `invdrive ablate`: the folder layout of one ablation table, and the table built from whatever
// (row, training seed) steps are finished in it (table2.json, table2.md, table2.png).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/metrics/hierarchical_bootstrap.h"
#include "tools/ablate_config.h"

namespace invd {

// DIR/rows/ROW/seed-S/: the weights, and per step (train, open loop, closed loop) its output
// and a done marker (JSON with the step's wall seconds, over every leg a stop signal ended, and
// its exit code) written only when the step finished.
struct AblationPaths {
  std::string dir;  // DIR/rows/ROW/seed-S
  std::string weights, train_log, train_done;
  std::string open_loop, open_loop_log, open_loop_done;        // open_loop: eval's --out folder
  std::string closed_loop, closed_loop_log, closed_loop_done;  // closed_loop: run's --out folder
};
AblationPaths ablationPaths(const std::string& out, const std::string& row, int seed);

// X.done.json -> X.stopped.json: the wall seconds and count of a step's legs that a stop signal
// ended, kept until the step finishes; its done marker then holds the sum over every leg.
std::string stoppedLegsPath(const std::string& done);

// The table of every finished step: per row the open-loop figures (mean over its seeds and per
// seed), the closed-loop figures, the difference from the full row with a hierarchical
// bootstrap interval (sim/metrics/hierarchical_bootstrap.h) and the wall time per phase.
nlohmann::json ablationTable(const AblationConfig& config, const std::string& out);

// Row - full of each open-loop figure that eval wrote per sample (OUT/rows/ROW/seed-S/open_loop/
// open_loop_samples.json, one file a training seed of each side), with a hierarchical bootstrap
// interval over training seeds, then evaluation samples shared by both sides: per figure
// {diff, ci_low, ci_high, full, row, samples, seeds_row, seeds_full}. Empty where a side has no
// file or the files hold different samples.
nlohmann::json openLoopDiffs(const std::vector<std::string>& full_files,
                             const std::vector<std::string>& row_files,
                             const HierarchicalOptions& options);

// OUT/table2.json, table2.md, table2.png and report.html (file names from config.name).
void writeAblationOutputs(const nlohmann::json& table, const std::string& out);
std::string ablationMarkdown(const nlohmann::json& table);

}  // namespace invd
