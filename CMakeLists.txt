cmake_minimum_required(VERSION 3.25)
project(InvDrive LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Line tables only (-g1): backtraces and sanitizer reports keep file and line, at little build
# cost (full -g made one LibTorch file, layers.cpp measured alone, take 42 s instead of 29 s).
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
find_program(CCACHE ccache)
if(CCACHE)
  # The sloppiness lets ccache cache files that use the precompiled LibTorch header.
  set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_SLOPPINESS=pch_defines,time_macros ${CCACHE})
endif()
add_compile_options(-Wall -Wextra)

# `tools/test --sanitize`: the simulator libraries and their tests (not planner/invdriver, which
# keeps the build short) with AddressSanitizer and UndefinedBehaviorSanitizer, errors fatal.
option(INVD_SIM_ONLY "build the simulator libraries and their tests only" OFF)
option(INVD_SANITIZE "build with -fsanitize=address,undefined" OFF)
option(INVD_FUZZ "clang only: libFuzzer coverage on every library, and the fuzz targets" OFF)
if(INVD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address)
  add_link_options(-fsanitize=address)
endif()
if(INVD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fcl REQUIRED)
find_package(Boost REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_library(SUMO_LIB sumocpp REQUIRED)
find_path(SUMO_INCLUDE libsumo/libsumo.h REQUIRED)
# Optional: the Python module and python: planners (tools/pybind/), here so every folder sees them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python of the invdrive module")
endif()
find_package(Python 3 COMPONENTS Interpreter Development)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()

# Every library includes from the repository root: #include "sim/world/types.h".
function(invd_library name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${A_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${A_DEPS})
endfunction()

# <torch/torch.h> is most of a LibTorch file's build time: 42 s of one here, 21 s with the header
# precompiled. It is precompiled once, for invd_invdriver (planner/invdriver/), and reused by the
# targets that name their LibTorch files here. Their other files skip it: it costs a file without
# LibTorch 12 s and 4 MB of object code.
function(invd_torch_pch target)
  if(NOT TARGET invd_invdriver)
    return()
  endif()
  if(target STREQUAL "invd_invdriver")
    target_precompile_headers(${target} PRIVATE <torch/torch.h>)
  else()
    target_precompile_headers(${target} REUSE_FROM invd_invdriver)
  endif()
  get_target_property(sources ${target} SOURCES)
  foreach(source IN LISTS sources)
    if(NOT source IN_LIST ARGN)
      set_source_files_properties(${source} TARGET_DIRECTORY ${target}
                                  PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
  endforeach()
endfunction()

add_subdirectory(sim/world)
add_subdirectory(sim/traffic)
add_subdirectory(sim/collision)
add_subdirectory(sim/metrics)
add_subdirectory(render)
add_subdirectory(planner)
add_subdirectory(sim/loop)
add_subdirectory(tools/report)
add_subdirectory(tools/suite)
# The Python module (tools/pybind/) links the simulator libraries into a shared object.
set_target_properties(invd_world invd_traffic invd_collision invd_metrics invd_render invd_planner
                      invd_loop invd_report invd_suite PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_subdirectory(tools/pybind)
if(NOT INVD_SIM_ONLY)
  add_subdirectory(tools)
endif()

enable_testing()
add_subdirectory(tests)
