// Names a stage of the planning call (backbone, BEV encoder, ...) as a LibTorch user scope, so
// that `invdrive bench planner --profile` can say where a call's time goes; free when nothing
// observes user scopes.
#pragma once

#include <ATen/record_function.h>

#include <utility>

namespace invd {

template <typename F>
auto profiledStage(const char* name, F&& stage) {
  RECORD_USER_SCOPE(name);
  return std::forward<F>(stage)();
}

}  // namespace invd
