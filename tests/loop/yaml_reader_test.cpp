// The plain-name rule that scenario, suite and ablation-row names follow.
#include "sim/loop/yaml_reader.h"

#include <gtest/gtest.h>

namespace invd {
namespace {

TEST(PlainName, OnePathComponentOfLettersDigitsDotsUnderscoresAndDashes) {
  for (const char* good : {"a", "Z9", "town_grid-dense.v2", "0", "a..b"})
    EXPECT_TRUE(isPlainName(good)) << good;
  for (const char* bad : {"", ".hidden", "-x", "_x", "a/b", "a b", "..", "é", "a\\b", "x:y"})
    EXPECT_FALSE(isPlainName(bad)) << bad;
}

}  // namespace
}  // namespace invd
