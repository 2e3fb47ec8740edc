#include "planner/invdriver/profile.h"

#include <torch/csrc/autograd/profiler_legacy.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include "planner/invdriver/bench.h"
#include "planner/invdriver/fast/fast_kernels.h"
#include "planner/invdriver/fast/fast_linear.h"
#include "planner/invdriver/fast/per_isa.h"
#include "planner/invdriver/inference.h"
#include "planner/invdriver/model/model.h"
#include "planner/invdriver/runtime.h"

namespace invd {
namespace {

namespace prof = torch::autograd::profiler;

// Operators whose profiler FLOP count is 2 x their multiply-adds.
bool countsMacs(const std::string& op) {
  return op == "aten::conv2d" || op == "aten::mm" || op == "aten::addmm" || op == "aten::bmm" ||
         op == "aten::baddbmm";
}

// a (..., m, k) @ b (..., k, n): numel(a) * n.
double smallMatmulMacs(const prof::LegacyEvent& e) {
  const auto shapes = e.shapes();
  if (shapes.size() < 2 || shapes[0].empty() || shapes[1].empty()) return 0;
  double macs = double(shapes[1].back());
  for (int64_t s : shapes[0]) macs *= double(s);
  return macs;
}

// q (N, Lq, d) and k (N, Lk, d): the scores and the weighted values, 2 * N * Lq * Lk * d.
double fusedAttentionMacs(const prof::LegacyEvent& e) {
  const auto shapes = e.shapes();
  if (shapes.size() < 2 || shapes[0].size() != 3 || shapes[1].size() != 3) return 0;
  return 2.0 * double(shapes[0][0]) * double(shapes[0][1]) * double(shapes[1][1]) *
         double(shapes[0][2]);
}

// x (..., K) and weight (N, K): numel(x) * N.
double fastLinearMacs(const prof::LegacyEvent& e) {
  const auto shapes = e.shapes();
  if (shapes.size() < 2 || shapes[0].empty() || shapes[1].size() != 2) return 0;
  double macs = double(shapes[1][0]);
  for (int64_t s : shapes[0]) macs *= double(s);
  return macs;
}

// The multiply-adds of an operator the profiler has no FLOP count for, or -1 if it does not
// count them.
double ownKernelMacs(const prof::LegacyEvent& e) {
  const std::string name = e.name();
  if (name == kSmallMatmulProfileName) return smallMatmulMacs(e);
  if (name == kFusedAttentionProfileName) return fusedAttentionMacs(e);
  if (name == kFastLinearProfileName) return fastLinearMacs(e);
  return -1;
}

struct Open {
  const prof::LegacyEvent* push;
  double child_us = 0;
  std::vector<std::string> stages;  // enclosing stages, innermost last
};

bool isStage(const std::string& name) { return name.rfind("invd::", 0) == 0; }

// Stage clocks: RecordFunction callbacks on user scopes only (profiledStage), so the operators
// run without observers. The callbacks are plain functions; they add to the map of the thread
// that is timing, which StageTimer sets for its lifetime.
using Clock = std::chrono::steady_clock;
thread_local std::map<std::string, double>* timed_stages = nullptr;

struct StageStart : at::ObserverContext {
  Clock::time_point t0 = Clock::now();
};
std::unique_ptr<at::ObserverContext> onStageStart(const at::RecordFunction&) {
  return std::make_unique<StageStart>();
}
void onStageEnd(const at::RecordFunction& fn, at::ObserverContext* ctx) {
  if (!timed_stages || !ctx) return;
  const auto t0 = static_cast<StageStart*>(ctx)->t0;
  (*timed_stages)[fn.name()] +=
      std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

class StageTimer {
 public:
  explicit StageTimer(std::map<std::string, double>& out)
      : handle_(at::addThreadLocalCallback(at::RecordFunctionCallback(&onStageStart, &onStageEnd)
                                               .scopes({at::RecordScope::USER_SCOPE}))) {
    timed_stages = &out;
  }
  ~StageTimer() {
    at::removeCallback(handle_);
    timed_stages = nullptr;
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  at::CallbackHandle handle_;
};

// Pairs every push with its pop per thread, adding inclusive and self times to `rows`; an
// operator's multiply-adds also count towards its innermost stage.
void accumulate(const prof::thread_event_lists& lists, std::map<std::string, OpProfileRow>& rows,
                std::vector<std::string>& stage_order) {
  for (const auto& events : lists) {
    std::vector<Open> stack;
    for (const auto& e : events) {
      if (e.kindStr() == "push") {
        Open open{&e, 0, {}};
        if (!stack.empty()) open.stages = stack.back().stages;
        if (isStage(e.name())) {
          open.stages.push_back(e.name());
          if (std::find(stage_order.begin(), stage_order.end(), e.name()) == stage_order.end())
            stage_order.push_back(e.name());
        }
        stack.push_back(open);
      } else if (e.kindStr() == "pop" && !stack.empty()) {
        const Open open = stack.back();
        stack.pop_back();
        const double us = open.push->cpuElapsedUs(e);
        OpProfileRow& r = rows[open.push->name()];
        r.op = open.push->name();
        ++r.calls;
        r.total_ms += us / 1000.0;
        r.self_ms += (us - open.child_us) / 1000.0;
        const double own = ownKernelMacs(*open.push);
        if (countsMacs(r.op) || own >= 0) {
          const double macs =
              own >= 0 ? own : double(const_cast<prof::LegacyEvent*>(open.push)->flops()) / 2;
          r.macs += macs;
          if (!open.stages.empty()) rows[open.stages.back()].macs += macs;
        }
        if (!stack.empty()) stack.back().child_us += us;
      }
    }
  }
}

double firstCpuMhz() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("cpu MHz", 0) == 0 && line.find(':') != std::string::npos)
      return std::atof(line.c_str() + line.find(':') + 1);
  return 0;
}

int fp32VectorLanes() {
#if defined(__x86_64__) && defined(__GNUC__)
  if (__builtin_cpu_supports("avx512f")) return 16;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return 8;
  return 4;
#else
  return 0;
#endif
}

double sgemmGflops(int threads) {
  torch::NoGradGuard no_grad;
  const int previous = at::get_num_threads();
  at::set_num_threads(std::max(1, threads));
  const int64_t n = 1024;
  auto a = torch::randn({n, n}), b = torch::randn({n, n}), out = torch::empty({n, n});
  for (int i = 0; i < 2; ++i) torch::mm_out(out, a, b);
  const int reps = 8;
  const auto t0 = Clock::now();
  for (int i = 0; i < reps; ++i) torch::mm_out(out, a, b);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  at::set_num_threads(previous);
  return 2.0 * double(n * n * n) * reps / std::max(s, 1e-9) / 1e9;
}

// OpenBLAS's core of the same vector width as the planner's own kernels; "" where none applies.
std::string kernelPathBlasCore() {
  switch (kernelIsaLevel()) {
    case 4:
      return avx512BlasCore();
    case 3:
      return "Haswell";
    default:
      return "";
  }
}

}  // namespace

ComputeCeiling measureComputeCeiling(int threads) {
  ComputeCeiling c;
  c.sgemm_gflops = sgemmGflops(threads);
  c.path_sgemm_gflops = c.sgemm_gflops;
  c.path_blas_core = blasCore();
  const std::string path_core = kernelPathBlasCore(), current = c.path_blas_core;
  if (!path_core.empty() && path_core != current && selectBlasCore(path_core)) {
    c.path_sgemm_gflops = sgemmGflops(threads);
    c.path_blas_core = path_core;
    selectBlasCore(current);  // leave the process as it was
  }
  c.clock_ghz = firstCpuMhz() / 1000.0;
  c.vector_lanes = fp32VectorLanes();
  c.nominal_gflops = std::max(1, threads) * c.clock_ghz * c.vector_lanes * 2 /*pipes*/ * 2;
  return c;
}

InferenceProfile profileCalls(const std::function<void()>& call, int threads, int iterations,
                              int warmup) {
  for (int i = 0; i < warmup; ++i) call();
  InferenceProfile p;
  p.threads = threads;
  p.iterations = std::max(1, iterations);
  std::map<std::string, double> stage_ms;
  {
    StageTimer timer(stage_ms);
    const auto t0 = Clock::now();
    for (int i = 0; i < p.iterations; ++i) call();
    p.unprofiled_call_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / p.iterations;
  }
  // Times from a pass without shapes; multiply-adds from a pass with them (recording shapes
  // costs time per operator).
  auto profiled = [&](bool shapes) {
    prof::enableProfilerLegacy(torch::profiler::impl::ProfilerConfig(
        torch::profiler::impl::ProfilerState::CPU, /*report_input_shapes=*/shapes,
        /*profile_memory=*/false, /*with_stack=*/false, /*with_flops=*/shapes));
    const auto t0 = Clock::now();
    for (int i = 0; i < p.iterations; ++i) call();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return std::make_pair(prof::disableProfilerLegacy(), ms);
  };
  const auto [timed, wall_ms] = profiled(false);
  const auto counted = profiled(true).first;
  std::map<std::string, OpProfileRow> rows, with_macs;
  std::vector<std::string> stage_order, unused;
  accumulate(timed, rows, stage_order);
  accumulate(counted, with_macs, unused);
  for (auto& [name, r] : rows) r.macs = with_macs.count(name) ? with_macs[name].macs : 0.0;
  p.call_ms = wall_ms / p.iterations;
  for (auto& [name, r] : rows) {
    if (name == "profiler::_record_function_enter" || name.rfind("[memory]", 0) == 0) continue;
    r.calls = (r.calls + p.iterations / 2) / p.iterations;
    r.self_ms /= p.iterations;
    r.total_ms /= p.iterations;
    r.macs /= p.iterations;
    if (isStage(name)) continue;
    p.macs += r.macs;
    p.ops.push_back(r);
  }
  for (const std::string& name : stage_order) {
    p.stages.push_back(rows[name]);
    p.stages.back().wall_ms = stage_ms[name] / p.iterations;
  }
  std::sort(p.ops.begin(), p.ops.end(),
            [](const OpProfileRow& a, const OpProfileRow& b) { return a.self_ms > b.self_ms; });
  p.ceiling = measureComputeCeiling(threads);
  return p;
}

InferenceProfile profileInference(const InvDriverConfig& config, int threads, int iterations,
                                  int warmup, bool reference_kernels,
                                  const std::string& checkpoint) {
  InvDriverPlannerOptions opts;
  opts.threads = threads;
  opts.reference_kernels = reference_kernels;
  opts.checkpoint = checkpoint;
  const InvDriverConfig model_config =
      checkpoint.empty() ? config : readCheckpointConfig(checkpoint);
  const CameraRig rig = CameraRig::nuscenes(model_config.image_width, model_config.image_height);
  InvDriverPlanner planner(model_config, rig, opts);
  Observation obs = syntheticObservation(rig);
  return profileCalls(
      [&] {
        planner.plan(obs);
        obs.time += 0.5;
      },
      threads, iterations, warmup);
}

std::string profileMarkdown(const InferenceProfile& p, size_t top) {
  std::string s;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "One planning call: %.1f ms (%d threads, mean of %d; %.1f ms under the "
                "profiler), %.3f GMAC.\n",
                p.unprofiled_call_ms, p.threads, p.iterations, p.call_ms, p.macs / 1e9);
  s += buf;
  const double gflops = p.gflops();
  const auto& c = p.ceiling;
  std::snprintf(buf, sizeof buf,
                "That is %.1f GFLOP/s: %.0f %% of a 1024^3 sgemm on the same %d threads with "
                "OpenBLAS's %s kernels, the planner's kernel width (%.1f GFLOP/s",
                gflops, 100.0 * gflops / std::max(c.path_sgemm_gflops, 1e-9), p.threads,
                c.path_blas_core.c_str(), c.path_sgemm_gflops);
  s += buf;
  if (c.path_sgemm_gflops != c.sgemm_gflops) {
    std::snprintf(buf, sizeof buf, "; %.1f with the process's own core", c.sgemm_gflops);
    s += buf;
  }
  s += ")";
  if (c.nominal_gflops > 0)
    std::snprintf(buf, sizeof buf,
                  " and %.0f %% of the nominal peak (%.1f GFLOP/s: %d threads x %.2f GHz x %d "
                  "fp32 lanes x 2 FMA pipes x 2)%s.\n\n",
                  100.0 * gflops / c.nominal_gflops, c.nominal_gflops, p.threads, c.clock_ghz,
                  c.vector_lanes,
                  std::max(c.sgemm_gflops, c.path_sgemm_gflops) > c.nominal_gflops
                      ? "; the sgemm beats that peak, so the cores run faster than the clock "
                        "/proc/cpuinfo reports"
                      : "");
  else
    std::snprintf(buf, sizeof buf, "; the nominal peak is unknown here.\n\n");
  s += buf;
  s += "| stage | wall ms | share | MMAC |\n|---|---:|---:|---:|\n";
  for (const auto& r : p.stages) {
    std::snprintf(buf, sizeof buf, "| %s | %.2f | %.1f %% | %.1f |\n", r.op.c_str(), r.wall_ms,
                  100.0 * r.wall_ms / std::max(p.unprofiled_call_ms, 1e-9), r.macs / 1e6);
    s += buf;
  }
  s += "\nOperators under the profiler (its overhead inflates the many small ones):\n\n"
       "| operator | calls | self ms | share | total ms | MMAC |\n|---|---:|---:|---:|---:|---:|\n";
  double self_sum = 0;
  for (const auto& r : p.ops) self_sum += r.self_ms;
  for (size_t i = 0; i < p.ops.size() && i < top; ++i) {
    const auto& r = p.ops[i];
    std::snprintf(buf, sizeof buf, "| `%s` | %lld | %.2f | %.1f %% | %.2f | %.1f |\n", r.op.c_str(),
                  static_cast<long long>(r.calls), r.self_ms,
                  100.0 * r.self_ms / std::max(self_sum, 1e-9), r.total_ms, r.macs / 1e6);
    s += buf;
  }
  return s;
}

}  // namespace invd
