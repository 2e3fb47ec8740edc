#include "sim/world/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace invd {

void replaceFileAtomically(const std::string& path,
                           const std::function<void(const std::string& tmp)>& write) {
  const std::string tmp = path + ".tmp" + std::to_string(getpid());
  try {
    write(tmp);
    const int fd = open(tmp.c_str(), O_RDONLY);
    if (fd < 0) throw std::runtime_error("cannot write " + tmp);
    const bool synced = fsync(fd) == 0;
    close(fd);
    if (!synced) throw std::runtime_error("cannot flush " + tmp + " to disk");
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename " + tmp + " to " + path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  replaceFileAtomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp);
  });
}

}  // namespace invd
