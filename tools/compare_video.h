// compare --video: the (scenario, seed) whose driving score differs most between the two sides,
// rerun by each side with a video, composed side by side into OUT/compare.mp4.
#pragma once

#include <string>

#include "tools/commands.h"

namespace invd {

// Reruns that one run per side (OUT/video/{a,b}/, kept when its video exists), writes
// OUT/compare.mp4 and OUT/compare_video.json (scenario, seed, both scores). Throws on failure.
void writeCompareVideo(const std::string& suite, const std::string& a_results,
                       const std::string& b_results, const CompareSide& a, const CompareSide& b,
                       const CompareArgs& args, const std::string& program);

}  // namespace invd
