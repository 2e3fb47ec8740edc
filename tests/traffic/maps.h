// Paths of the committed networks and scenarios, for tests.
#pragma once

#include <string>

namespace invd::test {

inline std::string mapPath(const std::string& name) {
  return std::string(INVD_SOURCE_DIR) + "/maps/" + name + ".net.xml";
}
inline std::string scenarioPath(const std::string& rel) {
  return std::string(INVD_SOURCE_DIR) + "/scenarios/" + rel;
}

}  // namespace invd::test
