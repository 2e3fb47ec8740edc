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

// The samples a stopped run left in `partial` that this run may keep: none unless its header is
// this run's (same split, checkpoint and shape), else the whole batches it holds, so that a
// resumed cache is the uninterrupted one byte for byte at the same batch size.
size_t resumablePrefix(const std::string& partial, const Header& want, uint64_t sample_bytes,
                       size_t batch) {
  std::ifstream f(partial, std::ios::binary);
  Header head{};
  if (!f || !f.read(reinterpret_cast<char*>(&head), sizeof head) ||
      std::memcmp(&head, &want, sizeof head) != 0)
    return 0;
  const uint64_t samples = (fs::file_size(partial) - sizeof head) / sample_bytes;
  return size_t(std::min<uint64_t>(samples, want.samples) / batch * batch);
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
  const uint64_t sample_bytes = uint64_t(head.d) * head.h * head.w * 2;
  const std::string partial = o.out + ".partial";
  const size_t first = resumablePrefix(partial, head, sample_bytes, bs);
  if (first > 0 && !o.quiet)
    std::fprintf(stderr, "[cache] resuming %s at %zu/%zu samples\n", partial.c_str(), first,
                 data.size());
  const auto t0 = std::chrono::steady_clock::now();
  int stopped_by = 0;  // the signal that stopped the run
  try {
    std::fstream f;
    if (first > 0) {
      fs::resize_file(partial, sizeof head + first * sample_bytes);
      f.open(partial, std::ios::binary | std::ios::in | std::ios::out);
      f.seekp(0, std::ios::end);
    } else {
      f.open(partial, std::ios::binary | std::ios::out | std::ios::trunc);
      f.write(reinterpret_cast<const char*>(&head), sizeof head);
    }
    if (!f) throw std::runtime_error(partial + ": cannot write");
    torch::NoGradGuard no_grad;
    for (size_t i = first; i < data.size(); i += bs) {
      if (o.stop_signal && (stopped_by = o.stop_signal()) != 0) {
        f.flush();
        throw std::runtime_error("stopped by signal " + std::to_string(stopped_by) + " after " +
                                 std::to_string(i) + " samples; " + partial +
                                 " keeps them for the next run");
      }
      std::vector<SampleHandle> handles;
      std::vector<SampleRef> refs;
      for (size_t j = i; j < std::min(data.size(), i + bs); ++j) {
        handles.push_back(data.get(j));
        refs.push_back(handles.back().ref());
      }
      const auto bev = model->forward(makeBatch(refs, cfg).input).bev.to(torch::kHalf).contiguous();
      f.write(reinterpret_cast<const char*>(bev.data_ptr()), std::streamsize(bev.nbytes()));
      if (!f) throw std::runtime_error(partial + ": write failed");
      const size_t done = std::min(data.size(), i + bs);
      if (o.quiet || (done % 400 >= bs && done != data.size())) continue;
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = double(done - first) / std::max(1e-9, secs);
      std::fprintf(stderr, "[cache] %zu/%zu samples | %.1f samples/s | ETA %.0f s\n", done,
                   data.size(), rate, double(data.size() - done) / std::max(1e-9, rate));
    }
    f.close();
    if (!f) throw std::runtime_error(partial + ": write failed");
    // Whole: flushed and renamed over the cache in one step.
    replaceFileAtomically(o.out, [&](const std::string& tmp) { fs::rename(partial, tmp); });
  } catch (const std::exception& e) {
    if (!stopped_by) fs::remove(partial);  // a failed write may have left it short of a batch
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
