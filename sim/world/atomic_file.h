// The one way InvDrive writes a file that must never be seen half-written (results, shards,
// checkpoints): a temporary beside the target, flushed to disk, then renamed over it.
#pragma once

#include <functional>
#include <string>

namespace invd {

// `write` fills the temporary path it is given; it is then fsynced and renamed onto `path`.
// Throws std::runtime_error naming the file when any step fails (the target is left as it was).
void replaceFileAtomically(const std::string& path,
                           const std::function<void(const std::string& tmp)>& write);

void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace invd
