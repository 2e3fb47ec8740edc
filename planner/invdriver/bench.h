// Micro-benchmarks of InVDriver for `invdrive bench planner`: grouped vs dense_masked (and full)
// intra-instance attention at the map decoder's size, and per-frame inference. Torch-free header.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "planner/invdriver/model/config.h"
#include "planner/planner.h"
#include "sim/world/camera_rig.h"

namespace invd {

struct AttentionBenchResult {
  int groups = 0, points = 0, dim = 0, heads = 0, threads = 0, iterations = 0;
  double grouped_ms = 0, dense_masked_ms = 0, full_ms = 0;  // mean per forward
  double speedup = 0;       // dense_masked_ms / grouped_ms ("attention_speedup")
  double max_abs_diff = 0;  // grouped vs dense_masked outputs
};

// One IntraAttention layer on (1, groups * points, dim) under inference mode. Both benchmarks
// call retainFreedMemory() (runtime.h) first.
AttentionBenchResult benchIntraAttention(int groups = 100, int points = 20, int dim = 64,
                                         int heads = 4, int threads = 2, int iterations = 20);

struct AttentionTrainingBenchResult {
  int groups = 0, points = 0, batch = 0, threads = 0, iterations = 0;
  double own_ms = 0, torch_ms = 0;  // mean forward + backward of the unmasked (full) layer
  double speedup = 0;               // torch_ms / own_ms
  double max_grad_diff = 0;         // largest difference of an input or parameter gradient
};

// One unmasked (full) IntraAttention layer in training, forward and backward on (batch, groups *
// points, dim): through attentionWithGradients (attention_grad.h) against the module's switch
// off (LibTorch's products and softmax, every score stored), alternating in one run.
AttentionTrainingBenchResult benchFullAttentionTraining(int groups = 100, int points = 20,
                                                        int batch = 16, int threads = 2,
                                                        int iterations = 6);

struct InferenceBenchResult {
  int threads = 0, iterations = 0;
  int64_t parameters = 0;
  double planner_ms_mean = 0, planner_ms_p50 = 0, planner_ms_p95 = 0, planner_ms_min = 0;
  double model_ms_mean = 0, preprocess_ms_mean = 0;
  // The same weights through LibTorch's own kernels (reference_kernels), timed alternately with
  // the above in the same run, and the largest difference of any plan point between the two (m).
  double reference_ms_mean = 0, reference_ms_p95 = 0;
  double plan_max_abs_diff = 0;
};

// The mean and the 95th percentile (nearest rank) of timings, milliseconds or any unit.
std::pair<double, double> meanAndP95(const std::vector<double>& v);

// Six random uint8 camera images in the rig's names and sizes (seeded), speed 8 m/s, a straight
// route ahead ending at the navigation target.
Observation syntheticObservation(const CameraRig& rig);

// InvDriverPlanner::plan on synthetic six-camera frames (the nuScenes-like rig at the config's
// image size, random weights), after `warmup` untimed frames; the reference-kernel planner's
// calls alternate with it.
InferenceBenchResult benchInference(const InvDriverConfig& config, int threads = 2,
                                    int iterations = 20, int warmup = 3);

// A whole planning call with the intra-instance layers masked (attention_mode grouped) against
// unmasked (full), calls alternating in one run (Table 2's speed claim); same sizes, the same
// random weights. The first call of each (always made, as warm-up) gives plan_difference.
struct AttentionModeCallResult {
  int threads = 0, iterations = 0;
  double masked_ms_mean = 0, masked_ms_p95 = 0;
  double unmasked_ms_mean = 0, unmasked_ms_p95 = 0;
  double speedup = 0;          // unmasked_ms_mean / masked_ms_mean
  double plan_difference = 0;  // largest difference of a plan point between the two (m)
};
AttentionModeCallResult benchAttentionModes(const InvDriverConfig& config, int threads = 2,
                                            int iterations = 10, int warmup = 2);

// A whole planning call of every row of an ablation (each its own architecture with random
// weights, seeded alike, on the same synthetic observation), the calls round-robin in one run and
// each round starting one row later, so that the host's drift falls on every row alike (Table 2's
// speed per row).
struct RowCallTiming {
  std::string name;
  double ms_mean = 0, ms_p95 = 0;
};
std::vector<RowCallTiming> benchRowCalls(
    const std::vector<std::pair<std::string, InvDriverConfig>>& rows, int threads = 2,
    int iterations = 10, int warmup = 1);

// The planner under the OpenBLAS kernels this process runs (blasCore(), runtime.h) against
// OpenBLAS's AVX-512 kernels for this CPU (avx512BlasCore()): one planner whose calls alternate
// between the two, the core switched before each call (so the switch is inside both timings),
// and the process's core restored at the end. available is false, and nothing is timed, when
// the process already runs the AVX-512 core or either is unknown.
struct BlasCoreBenchResult {
  bool available = false;
  std::string core, avx512_core;
  int iterations = 0;
  double core_ms_mean = 0, core_ms_p95 = 0;
  double avx512_ms_mean = 0, avx512_ms_p95 = 0;
  double plan_max_abs_diff = 0;  // largest difference of a plan point between the two (m)
};
BlasCoreBenchResult benchBlasCores(const InvDriverConfig& config, int threads = 2,
                                   int iterations = 20, int warmup = 2);

// A planning call of InVDriver on ground-truth perception (InvDriverPlanner::planScene, random
// weights of `config`, which must have perception ground_truth) on a busy synthetic scene: 24 map
// elements and 12 agents in range.
struct GroundTruthPlanningBenchResult {
  int threads = 0, iterations = 0;
  int64_t parameters = 0;
  double ms_mean = 0, ms_p95 = 0;
};
GroundTruthPlanningBenchResult benchGroundTruthPlanning(const InvDriverConfig& config,
                                                        int threads = 2, int iterations = 50,
                                                        int warmup = 3);

}  // namespace invd
