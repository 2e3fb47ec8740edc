#include "planner/invdriver/train/bev_cache.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "planner/invdriver/model/model.h"
#include "planner/invdriver/runtime.h"
#include "planner/invdriver/train/batch.h"
#include "sim/world/atomic_file.h"

namespace invd {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'I', 'N', 'V', 'D', 'B', 'E', 'V', '\0'};
constexpr uint32_t kVersion = 1;

// Little-endian on the hosts InvDrive builds for (x86-64), as the shards.
struct Header {
  char magic[8];
  uint32_t version, d, h, w;
  uint64_t samples, split_fingerprint, weights_fingerprint;
};

uint64_t fnv1a(const void* bytes, size_t n, uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(bytes);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

uint64_t fileFingerprint(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot read");
  uint64_t h = 1469598103934665603ull;
  std::vector<char> buf(1 << 20);
  while (f) {
    f.read(buf.data(), std::streamsize(buf.size()));
    h = fnv1a(buf.data(), size_t(f.gcount()), h);
  }
  return h;
}

}  // namespace

uint64_t splitFingerprint(const ShardDataset& data) {
  uint64_t h = 1469598103934665603ull;
  std::vector<uint64_t> counts(data.numShards(), 0);
  for (size_t i = 0; i < data.size(); ++i) ++counts[data.locate(i).first];
  for (size_t s = 0; s < data.numShards(); ++s) {
    const std::string name = fs::path(data.shardPaths()[s]).filename().string();
    h = fnv1a(name.data(), name.size(), h);
    h = fnv1a(&counts[s], sizeof counts[s], h);
  }
  return h;
}

int writeBevCache(const BevCacheOptions& o) {
  auto fail = [](const std::string& m) {
    std::cerr << "cache-features: " << m << "\n";
    return 1;
  };
  torch::set_num_threads(std::max(1, o.threads));
  retainFreedMemory();
  ShardDataset data(o.data_dir, /*preload=*/false);
  if (data.size() == 0) return fail("no samples under " + o.data_dir + "/shards");
  InvDriverConfig cfg;
  InvDriverModel model{nullptr};
  Header head{};
  try {
    cfg = readCheckpointConfig(o.weights);
    if (groundTruthPerception(cfg))
      return fail(o.weights + ": ground-truth perception has no BEV to cache");
    model = InvDriverModel(cfg);
    loadCheckpoint(o.weights, model);
    model->eval();
    head.weights_fingerprint = fileFingerprint(o.weights);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  std::memcpy(head.magic, kMagic, sizeof kMagic);
  head.version = kVersion;
  head.d = uint32_t(cfg.embed_dim);
  head.h = uint32_t(cfg.bev_size_y);
  head.w = uint32_t(cfg.bev_size_x);
  head.samples = data.size();
  head.split_fingerprint = splitFingerprint(data);
  const size_t bs = size_t(std::max(1, o.batch_size));
  const auto t0 = std::chrono::steady_clock::now();
  int stopped_by = 0;  // the signal that stopped the run
  try {
    replaceFileAtomically(o.out, [&](const std::string& tmp) {
      std::ofstream f(tmp, std::ios::binary);
      f.write(reinterpret_cast<const char*>(&head), sizeof head);
      torch::NoGradGuard no_grad;
      for (size_t i = 0; i < data.size(); i += bs) {
        if (o.stop_signal && (stopped_by = o.stop_signal()) != 0)
          throw std::runtime_error("stopped by signal " + std::to_string(stopped_by) + " after " +
                                   std::to_string(i) + " samples; nothing written");
        std::vector<SampleHandle> handles;
        std::vector<SampleRef> refs;
        for (size_t j = i; j < std::min(data.size(), i + bs); ++j) {
          handles.push_back(data.get(j));
          refs.push_back(handles.back().ref());
        }
        const auto bev =
            model->forward(makeBatch(refs, cfg).input).bev.to(torch::kHalf).contiguous();
        f.write(reinterpret_cast<const char*>(bev.data_ptr()), std::streamsize(bev.nbytes()));
        if (!f) throw std::runtime_error(tmp + ": write failed");
        const size_t done = std::min(data.size(), i + bs);
        if (o.quiet || (done % 400 >= bs && done != data.size())) continue;
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double rate = double(done) / std::max(1e-9, secs);
        std::fprintf(stderr, "[cache] %zu/%zu samples | %.1f samples/s | ETA %.0f s\n", done,
                     data.size(), rate, double(data.size() - done) / rate);
      }
    });
  } catch (const std::exception& e) {
    const int rc = fail(e.what());
    return stopped_by ? 128 + stopped_by : rc;
  }
  if (!o.quiet) std::cerr << "cache-features: wrote " << o.out << "\n";
  return 0;
}

BevCache::BevCache(const std::string& path, const ShardDataset& data, const InvDriverConfig& c)
    : path_(path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot read the BEV cache");
  Header head{};
  f.read(reinterpret_cast<char*>(&head), sizeof head);
  if (!f || std::memcmp(head.magic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error(path + ": not a BEV cache (bad magic)");
  if (head.version != kVersion)
    throw std::runtime_error(path + ": BEV cache version " + std::to_string(head.version) +
                             ", this build reads " + std::to_string(kVersion));
  if (head.samples != data.size() || head.split_fingerprint != splitFingerprint(data))
    throw std::runtime_error(path + ": cached from another split (" + std::to_string(head.samples) +
                             " samples; this one has " + std::to_string(data.size()) +
                             " or other shards)");
  if (int64_t(head.d) != c.embed_dim || int64_t(head.h) != c.bev_size_y ||
      int64_t(head.w) != c.bev_size_x)
    throw std::runtime_error(path + ": features of " + std::to_string(head.d) + " x " +
                             std::to_string(head.h) + " x " + std::to_string(head.w) +
                             "; the model's BEV is " + std::to_string(c.embed_dim) + " x " +
                             std::to_string(c.bev_size_y) + " x " + std::to_string(c.bev_size_x));
  d_ = head.d;
  h_ = head.h;
  w_ = head.w;
  samples_ = head.samples;
  weights_fingerprint_ = head.weights_fingerprint;
  const uintmax_t want = sizeof(Header) + samples_ * uintmax_t(d_ * h_ * w_) * 2;
  if (fs::file_size(path) != want)
    throw std::runtime_error(path + ": " + std::to_string(fs::file_size(path)) +
                             " bytes; the header says " + std::to_string(want));
}

torch::Tensor BevCache::read(const std::vector<size_t>& indices) const {
  const int64_t per = d_ * h_ * w_;
  auto half = torch::empty({int64_t(indices.size()), d_, h_, w_}, torch::kHalf);
  std::ifstream f(path_, std::ios::binary);
  for (size_t k = 0; k < indices.size(); ++k) {
    if (indices[k] >= samples_)
      throw std::out_of_range(path_ + ": sample " + std::to_string(indices[k]) + " of " +
                              std::to_string(samples_));
    f.seekg(std::streamoff(sizeof(Header) + indices[k] * uint64_t(per) * 2));
    f.read(reinterpret_cast<char*>(half[int64_t(k)].data_ptr()), std::streamsize(per * 2));
    if (!f) throw std::runtime_error(path_ + ": short read");
  }
  return half.to(torch::kFloat);
}

}  // namespace invd
