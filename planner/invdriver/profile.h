// Where one InVDriver planning call spends its time, operator by operator (LibTorch's profiler),
// and how many multiply-adds it does (the profiler's FLOP counts of convolutions and matrix
// products, halved). For `invdrive bench planner --profile`. Torch-free header.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planner/invdriver/model/config.h"

namespace invd {

struct OpProfileRow {
  std::string op;       // e.g. "aten::conv2d"
  int64_t calls = 0;    // per planning call
  double self_ms = 0;   // per planning call, excluding the operators it called
  double total_ms = 0;  // per planning call, including them
  double macs = 0;      // multiply-adds per planning call (convolutions and matrix products)
  double wall_ms = 0;   // stages only: wall time per call, measured without the profiler
};

// What these threads can do, for the planner's GFLOP/s to be read against: a measured ceiling (a
// 1024^3 single-precision product through LibTorch's BLAS) and a nominal peak (threads x the
// reported clock x the widest vector the CPU reports x 2 FMA pipes x 2 FLOP). The peak assumes
// every thread has a core and two full-width FMA pipes of its own. It bounds the machine only if
// the reported clock is the running one: this VM reports its 2.1 GHz time-stamp clock, and with
// OpenBLAS's AVX-512 kernels a 1024^3 sgemm ran above that "peak" (333 against 268 GFLOP/s).
struct ComputeCeiling {
  double sgemm_gflops = 0;  // measured, at the profile's thread count
  // The same product with OpenBLAS's kernels of the planner's own kernels' vector width (its
  // AVX-512 core on the avx512 path, Haswell on the avx2 one), so that each path is read against
  // a ceiling of its own width; equal to sgemm_gflops where the process already runs that core.
  double path_sgemm_gflops = 0;
  std::string path_blas_core;  // the core that measured path_sgemm_gflops
  double nominal_gflops = 0;   // 0 where the clock or the vector width is unknown
  double clock_ghz = 0;        // first "cpu MHz" of /proc/cpuinfo (the current clock)
  int vector_lanes = 0;        // fp32 lanes: 16 (AVX-512), 8 (AVX2 with FMA), 4 otherwise
};

struct InferenceProfile {
  int threads = 0, iterations = 0;
  double call_ms = 0;                // mean wall time of a planning call while profiled
  double unprofiled_call_ms = 0;     // the same with only the stage clocks running
  double macs = 0;                   // multiply-adds of one call, summed over `ops`
  std::vector<OpProfileRow> ops;     // LibTorch operators, by self_ms, largest first
  std::vector<OpProfileRow> stages;  // the call's named stages ("invd::backbone", ...), in order
  ComputeCeiling ceiling;
  // 2 x multiply-adds per unprofiled call time.
  double gflops() const { return 2.0 * macs / std::max(unprofiled_call_ms, 1e-9) / 1e6; }
};

ComputeCeiling measureComputeCeiling(int threads);

// Profiles `call` (after `warmup` unprofiled calls), run on `threads` threads.
InferenceProfile profileCalls(const std::function<void()>& call, int threads, int iterations,
                              int warmup);

// Profiles InvDriverPlanner::plan on the synthetic frames of benchInference (bench.h), after
// `warmup` unprofiled calls, each call 0.5 s (one planning tick) after the last, so that a
// temporal_bev model fuses its previous tick as in closed loop. Random weights of `config`, or,
// where `checkpoint` is given, that checkpoint with the config stored in it. The profiler's own
// overhead inflates the times a little.
InferenceProfile profileInference(const InvDriverConfig& config, int threads = 2,
                                  int iterations = 5, int warmup = 3,
                                  bool reference_kernels = false,
                                  const std::string& checkpoint = "");

// Markdown: the stages with their total time and multiply-adds, then the `top` operators with
// the largest self time.
std::string profileMarkdown(const InferenceProfile& p, size_t top = 25);

}  // namespace invd
