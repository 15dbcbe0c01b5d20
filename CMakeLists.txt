# mwf — mapping while following. Top-level build; see README.md "Architecture".
cmake_minimum_required(VERSION 3.22)
project(mwf LANGUAGES C CXX VERSION 0.1)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# No contraction of a·b + c into fused multiply-adds: floating-point results then do not depend on
# whether the target has FMA (x86-64 baseline has none, aarch64 and -march=native builds do) or on
# which expressions a compiler chooses to fuse, so runs stay bit for bit the same across builds, and
# the scan matcher's vector lanes equal its scalar arithmetic (core/slam/rbpf/scan_matcher.cpp).
add_compile_options(-ffp-contract=off)

option(MWF_WERROR "Treat warnings in project code as errors" OFF)
option(MWF_BUILD_BENCH "Build Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(mwf)

# Where the shared real-data folder lives (absent on a user's clone: tests skip).
set(MWF_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "shared data folder")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(box2d CONFIG REQUIRED)
find_package(GTest REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(octomap CONFIG REQUIRED)
find_package(nanoflann CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Ceres REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(benchmark CONFIG)
mwf_find_opencv_ml()

enable_testing()
include(GoogleTest)

# Every top-level folder (and every sub-folder of it that has a CMakeLists.txt) adds its own targets.
foreach(dir core agents sim hw bench tests)
  add_subdirectory(${dir})
endforeach()
