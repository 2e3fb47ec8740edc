// Seeded perception error for InVDriver on ground-truth perception: a copy of a sample's scene
// with agent positions and headings jittered, agents missed, false agents added and map points
// jittered (PerceptionNoiseConfig). Torch-free; the targets a model is trained on stay clean.
#pragma once

#include <cstdint>

#include "planner/dataset.h"
#include "planner/invdriver/model/config.h"

namespace invd {

// Whether any of the noise's values is non-zero.
bool anyNoise(const PerceptionNoiseConfig& noise);

// The scene as a noisy perception would report it. `key` names the sample (noiseKey); the same
// noise config and key give the same result. With no noise the sample is returned unchanged.
DatasetSample perceiveWithNoise(const DatasetSample& sample, const PerceptionNoiseConfig& noise,
                                uint64_t key);

// A sample's key for the noise: its scenario, seed and time (so the noise does not depend on the
// order samples are read in).
uint64_t noiseKey(const std::string& scenario, int seed, double time);

}  // namespace invd
