// Compile-time check shared by the planner tests: whether a planner type has any plan() that
// accepts the ground-truth Scene (detection idiom).
#pragma once

#include <type_traits>
#include <utility>

#include "planner/planner.h"

namespace invd {

template <class T, class = void>
struct TakesScene : std::false_type {};
template <class T>
struct TakesScene<T, std::void_t<decltype(std::declval<T&>().plan(
                         std::declval<const Observation&>(), std::declval<const Scene&>()))>>
    : std::true_type {};

}  // namespace invd
