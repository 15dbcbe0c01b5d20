# Project-wide CMake helpers: warnings, tests, optional sub-folders.

# Warnings on for every project target (-Werror under MWF_WERROR, which CI sets).
function(mwf_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Woverloaded-virtual)
  if(MWF_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# mwf_library(NAME SOURCES ... LIBS ...): a static library rooted at the repo top for includes.
function(mwf_library name)
  cmake_parse_arguments(A "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${A_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${A_LIBS})
  mwf_warnings(${name})
endfunction()

# mwf_test(NAME LABEL unit|scenario|data SOURCES ... LIBS ...): a GoogleTest program whose tests
# ctest discovers and labels (ctest -L unit / -L scenario).
function(mwf_test name)
  cmake_parse_arguments(A "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT A_LABEL)
    set(A_LABEL unit)
  endif()
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE MWF_SHARED_DIR="${MWF_SHARED_DIR}"
                                             MWF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mwf_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${A_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

# Adds every immediate sub-folder of the current folder that has a CMakeLists.txt, sorted.
macro(mwf_add_subfolders)
  file(GLOB _mwf_children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
  list(SORT _mwf_children)
  foreach(_c ${_mwf_children})
    get_filename_component(_d ${_c} DIRECTORY)
    add_subdirectory(${_d})
  endforeach()
endmacro()

# OpenCV's ml module ships no CMake config in Debian 12: find header and libraries directly.
function(mwf_find_opencv_ml)
  find_path(OPENCV_ML_INCLUDE opencv2/ml.hpp PATH_SUFFIXES opencv4 REQUIRED)
  find_library(OPENCV_ML_LIB opencv_ml REQUIRED)
  find_library(OPENCV_CORE_LIB opencv_core REQUIRED)
  add_library(mwf_opencv_ml INTERFACE)
  target_include_directories(mwf_opencv_ml SYSTEM INTERFACE ${OPENCV_ML_INCLUDE})
  target_link_libraries(mwf_opencv_ml INTERFACE ${OPENCV_ML_LIB} ${OPENCV_CORE_LIB})
endfunction()
