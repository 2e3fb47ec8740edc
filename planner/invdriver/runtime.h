// Process-wide settings that make LibTorch fast on this machine; torch-free.
#pragma once

#include <cstddef>
#include <string>

namespace invd {

// Raises glibc's mmap and trim thresholds so that freed tensor memory stays in the heap and is
// reused, instead of being unmapped and page-faulted in again on the next forward. Page faults are
// expensive on this VM: touching a fresh 36 MB buffer took ~90 ms, a reused one 0.8 ms; the
// grouped intra attention at 100x20 went from 19.6 to 3.5 ms. Affects the whole process (its
// resident memory then stays at its peak); call once at start-up. Returns false if glibc refused.
bool retainFreedMemory(size_t threshold_bytes = size_t(1) << 30);

// LibTorch's intra-op threads are OpenMP (libgomp) threads that spin while they wait. On the
// shared 2-core machine with other processes running (load ~3.5), two torch threads ran a frame
// in ~1.6 s instead of ~80 ms; with OMP_WAIT_POLICY=PASSIVE they took ~85 ms. libgomp reads the
// variable when the process starts, so a parent must set it in the environment of its children
// (suite workers). True if this process runs with it.
bool ompWaitPolicyPassive();

// The kernel family OpenBLAS runs (its OPENBLAS_CORETYPE names: "Haswell", "SkylakeX", ...), or
// "" when the process's BLAS is not OpenBLAS with run-time dispatch.
std::string blasCore();

// Switches OpenBLAS to the named kernel family (a name OPENBLAS_CORETYPE takes) through its
// exported gotoblas_dynamic_quit/init. Call while no other thread is inside BLAS. False, and
// nothing changed, if the BLAS is not OpenBLAS, the name is not one of its cores, or the CPU lacks
// the family's instructions.
bool selectBlasCore(const std::string& name);

// OpenBLAS's AVX-512 core for this CPU, the one its own detection gives (Cooperlake with
// AVX512-BF16, else SkylakeX); "" without AVX-512 (F, DQ, BW, VL) or without OpenBLAS. OpenBLAS
// reads OPENBLAS_CORETYPE when it loads, and this machine's environment sets it to Haswell, the
// AVX2 kernels: a 1024^3 sgemm on the two cores ran at ~175 GFLOP/s with them and ~320 with
// SkylakeX. InvDrive keeps the environment's choice (results stay bit-identical across hosts
// that share it); `invdrive bench planner` times the planner under both.
std::string avx512BlasCore();

}  // namespace invd
