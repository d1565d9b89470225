cmake_minimum_required(VERSION 3.22)
project(specula VERSION 0.1.0 LANGUAGES CXX)

# ---- options ------------------------------------------------------------------------------------
# The lane sets built into the library and the programs: `dispatch` (x86-64 default) builds both
# the AVX2+FMA and the portable lanes and chooses at run time from the CPU (SPECULA_LANES forces
# one); `avx2` or `scalar` builds only that one (an avx2-only build refuses a CPU without AVX2).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set(_specula_default_simd dispatch)
else()
  set(_specula_default_simd scalar)
endif()
set(SPECULA_SIMD ${_specula_default_simd} CACHE STRING
    "Lane sets: dispatch (AVX2+FMA and portable, chosen at run time), avx2 or scalar (one only)")
set_property(CACHE SPECULA_SIMD PROPERTY STRINGS dispatch avx2 scalar)
if(SPECULA_SIMD STREQUAL "dispatch")
  set(SPECULA_LANE_SETS avx2 portable)
elseif(SPECULA_SIMD STREQUAL "avx2")
  set(SPECULA_LANE_SETS avx2)
elseif(SPECULA_SIMD STREQUAL "scalar")
  set(SPECULA_LANE_SETS portable)
else()
  message(FATAL_ERROR "SPECULA_SIMD must be dispatch, avx2 or scalar, not '${SPECULA_SIMD}'")
endif()
# Apps, tests and benchmarks are built by default only when specula is the top-level project
# (not when a parent project pulls it in with add_subdirectory).
option(SPECULA_BUILD_TESTS "Build the GoogleTest suite (run by ctest)" ${PROJECT_IS_TOP_LEVEL})
option(SPECULA_BUILD_BENCH "Build the Google Benchmark programs in bench/" ${PROJECT_IS_TOP_LEVEL})
option(SPECULA_BUILD_APPS "Build the specula command line (needs OpenImageIO, CLI11)" ${PROJECT_IS_TOP_LEVEL})
option(SPECULA_INSTALL "Install the library, its headers and CMake/pkg-config files" ON)
set(SPECULA_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
# The Khronos glTF sample models that tests and bench_gltf_import read (the tests that need them
# skip, saying how to get them, when the folder is absent or empty).
if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/../shared/models")
  set(_specula_default_models_dir "${PROJECT_SOURCE_DIR}/../shared/models")
else()
  set(_specula_default_models_dir "")
endif()
set(SPECULA_MODELS_DIR "${_specula_default_models_dir}" CACHE PATH
    "Folder of the Khronos glTF sample models (<Model>/glTF/<Model>.gltf); empty: tests that need them skip")
option(SPECULA_WARNINGS_AS_ERRORS "Build specula's own targets with -Werror" OFF)
option(SPECULA_FUZZ "Build the libFuzzer targets in fuzz/ (clang; docs/reliability.md)" OFF)

# The default build type is a cache setting, so only the top-level project may choose it; the
# variables below are scoped to specula's directories and do not reach a parent project.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Flags every specula target gets: warnings and no contraction (fma is written explicitly, so
# results do not depend on the optimiser; docs/design.md determinism). The lane ISA is a lane
# set's (cmake/lane_sets.cmake): everything else is compiled for baseline x86-64.
add_library(specula_flags INTERFACE)
target_compile_features(specula_flags INTERFACE cxx_std_20)
target_compile_options(specula_flags INTERFACE -Wall -Wextra -Wshadow -ffp-contract=off)
if(SPECULA_WARNINGS_AS_ERRORS)
  target_compile_options(specula_flags INTERFACE -Werror)
endif()
if(SPECULA_SANITIZE)
  target_compile_options(specula_flags INTERFACE -fsanitize=${SPECULA_SANITIZE} -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=all)
  target_link_options(specula_flags INTERFACE -fsanitize=${SPECULA_SANITIZE})
endif()

# ---- dependencies -------------------------------------------------------------------------------
include(GNUInstallDirs)
find_package(glm REQUIRED CONFIG)
if(SPECULA_FUZZ)
  include(fuzz/tinygltf_instrumented.cmake)  # tinygltf compiled with the sanitizers
else()
  find_package(TinyGLTF REQUIRED CONFIG)
endif()
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)   # glTF images (scene/image_decode.cpp)
find_package(JPEG REQUIRED)

# ---- the library --------------------------------------------------------------------------------
# One concept per file: every .cpp under shading/, raster/, renderer/ is lane code, compiled once
# per lane set (position-independent, hidden visibility: only SPECULA_API symbols are exported),
# but for the baseline glue listed below; scene/ (scene loading) is baseline too.
include(cmake/lane_sets.cmake)
file(GLOB_RECURSE SPECULA_LANE_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/shading/*.cpp ${PROJECT_SOURCE_DIR}/raster/*.cpp
     ${PROJECT_SOURCE_DIR}/renderer/*.cpp)
file(GLOB_RECURSE SPECULA_SCENE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scene/*.cpp)
# The public API's entry glue, the CPU check, the dispatcher and the worker threads: they run
# once per call, so they are compiled for every x86-64 and reach lane code only through the
# chosen set's table (dispatch/lane_set.h).
set(SPECULA_GLUE_SOURCES
    ${PROJECT_SOURCE_DIR}/shading/cpu_support.cpp ${PROJECT_SOURCE_DIR}/renderer/renderer.cpp
    ${PROJECT_SOURCE_DIR}/renderer/cosn_api.cpp ${PROJECT_SOURCE_DIR}/renderer/scene_api.cpp
    ${PROJECT_SOURCE_DIR}/renderer/version.cpp ${PROJECT_SOURCE_DIR}/renderer/worker_pool.cpp
    ${PROJECT_SOURCE_DIR}/dispatch/lane_choice.cpp)
list(REMOVE_ITEM SPECULA_LANE_SOURCES ${SPECULA_GLUE_SOURCES})
list(APPEND SPECULA_LANE_SOURCES ${PROJECT_SOURCE_DIR}/dispatch/lane_set_entry.cpp)
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/include/specula/version.h @ONLY)

# What every part of specula is compiled with: the source root, the public headers, GLM.
add_library(specula_common INTERFACE)
target_include_directories(specula_common INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(specula_common INTERFACE glm::glm TinyGLTF::TinyGLTF PNG::PNG JPEG::JPEG
                                               Threads::Threads specula_flags)
# The baseline glue, and a baseline main (dispatch/dispatch_main.cpp); they see the sets built
# (SPECULA_LANE_SETS_AVX2, SPECULA_LANE_SETS_PORTABLE), as the tests do.
add_library(specula_glue_usage INTERFACE)
target_link_libraries(specula_glue_usage INTERFACE specula_common)
add_library(specula_lane_sets_built INTERFACE)
foreach(set ${SPECULA_LANE_SETS})
  string(TOUPPER ${set} SET)
  target_compile_definitions(specula_lane_sets_built INTERFACE SPECULA_LANE_SETS_${SET}=1)
endforeach()
target_link_libraries(specula_glue_usage INTERFACE specula_lane_sets_built)
add_library(specula_glue OBJECT ${SPECULA_SCENE_SOURCES} ${SPECULA_GLUE_SOURCES})
target_link_libraries(specula_glue PRIVATE specula_glue_usage)
set(SPECULA_OBJECT_TARGETS specula_glue)
foreach(set ${SPECULA_LANE_SETS})
  # A lane set's flags; code compiled with them (lane sources, internal tests) sees its lanes.
  add_library(specula_set_flags_${set} INTERFACE)
  target_compile_definitions(specula_set_flags_${set} INTERFACE SPECULA_LANE_SET_NAME=${set})
  # Static locals of inline functions as weak symbols, not STB_GNU_UNIQUE (which the partial
  # link could not make local); GCC's default. Clang emits no unique symbols and has no flag.
  target_compile_options(specula_set_flags_${set} INTERFACE
                         $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  if(set STREQUAL "avx2")
    target_compile_options(specula_set_flags_${set} INTERFACE -mavx2 -mfma)
    target_compile_definitions(specula_set_flags_${set} INTERFACE SPECULA_SIMD_AVX2=1)
  endif()
  add_library(specula_lane_set_${set}_raw INTERFACE)
  target_link_libraries(specula_lane_set_${set}_raw INTERFACE specula_common specula_set_flags_${set})
  add_library(specula_lanes_${set} OBJECT ${SPECULA_LANE_SOURCES})
  target_link_libraries(specula_lanes_${set} PRIVATE specula_lane_set_${set}_raw)
  list(APPEND SPECULA_OBJECT_TARGETS specula_lanes_${set})
  set(SPECULA_LANE_OBJECT_${set} ${PROJECT_BINARY_DIR}/specula_lanes_${set}.o)
  specula_partial_link(${SPECULA_LANE_OBJECT_${set}} ${set} "$<TARGET_OBJECTS:specula_lanes_${set}>"
                       specula_lane_set_${set} specula_lanes_${set})
  list(APPEND SPECULA_LANE_OBJECTS ${SPECULA_LANE_OBJECT_${set}})
endforeach()
set_target_properties(${SPECULA_OBJECT_TARGETS} PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The rasterizer and the shaders convert between fixed point, int and float on purpose: there every
# narrowing conversion is written out as a cast. Sign conversions are not checked: they are the
# int tile, row and lane indices into std::vector and arrays, all non-negative by construction.
file(GLOB_RECURSE SPECULA_CONVERSION_CHECKED_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/raster/*.cpp ${PROJECT_SOURCE_DIR}/shading/*.cpp)
set_property(SOURCE ${SPECULA_CONVERSION_CHECKED_SOURCES} APPEND
             PROPERTY COMPILE_OPTIONS -Wconversion -Wno-sign-conversion)

# SONAME policy: while the major version is 0, every minor version may change the ABI, so the
# soname carries both (libspecula.so.0.1); from 1.0 on, only a major version breaks it
# (libspecula.so.1). cmake/abi_symbols.txt lists the exported symbols; a test compares.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(SPECULA_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(SPECULA_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
foreach(kind static shared)
  if(kind STREQUAL static)
    set(target specula)
    add_library(specula STATIC $<TARGET_OBJECTS:specula_glue> ${SPECULA_LANE_OBJECTS})
  else()
    set(target specula_shared)
    add_library(specula_shared SHARED $<TARGET_OBJECTS:specula_glue> ${SPECULA_LANE_OBJECTS})
    set_target_properties(specula_shared PROPERTIES OUTPUT_NAME specula VERSION ${PROJECT_VERSION}
                          SOVERSION ${SPECULA_SOVERSION})
    # Exports only specula's own namespace (the SPECULA_API symbols: everything else is hidden).
    target_link_options(specula_shared PRIVATE
                        -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/exports.map -Wl,--no-undefined)
    set_property(TARGET specula_shared APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/exports.map)
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC glm::glm Threads::Threads PRIVATE TinyGLTF::TinyGLTF PNG::PNG JPEG::JPEG)
  if(SPECULA_SANITIZE)
    target_link_options(${target} PUBLIC $<BUILD_INTERFACE:-fsanitize=${SPECULA_SANITIZE}>)
  endif()
endforeach()
add_library(specula::specula ALIAS specula_shared)
add_library(specula::specula_static ALIAS specula)

# Internal targets (tests) see the source tree and call lane code directly: specula_internal_<set>
# is the library with that set's lane objects unlocalized (and the other sets as in the library),
# and compiles its users with the set's flags. specula_internal is the first set's.
foreach(set ${SPECULA_LANE_SETS})
  set(others ${SPECULA_LANE_SETS})
  list(REMOVE_ITEM others ${set})
  set(other_objects "")
  foreach(other ${others})
    list(APPEND other_objects ${SPECULA_LANE_OBJECT_${other}})
  endforeach()
  add_library(specula_internal_${set} STATIC $<TARGET_OBJECTS:specula_glue>
                                             $<TARGET_OBJECTS:specula_lanes_${set}> ${other_objects})
  target_link_libraries(specula_internal_${set} PUBLIC specula_lane_set_${set}_raw)
endforeach()
list(GET SPECULA_LANE_SETS 0 SPECULA_FIRST_LANE_SET)
add_library(specula_internal ALIAS specula_internal_${SPECULA_FIRST_LANE_SET})

if(SPECULA_INSTALL)
  include(cmake/install.cmake)
endif()
if(SPECULA_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SPECULA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPECULA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SPECULA_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
# No AVX instruction in the baseline objects and the portable set, and no global symbol but the
# entry points in any set (scripts/check_lane_isolation.py): the final link can never hand an
# AVX2 copy of an inline function or template instantiation to the baseline path. Not in
# sanitizer builds: the sanitizers add module constructors of their own (prioritised
# .init_array.NNNNN sections, which register instrumented globals and run no lane code).
if(SPECULA_BUILD_TESTS AND NOT SPECULA_SANITIZE)
  get_property(_specula_parts GLOBAL PROPERTY SPECULA_LANE_SET_PARTS)
  set(_specula_sets ${SPECULA_LANE_OBJECTS} ${_specula_parts})
  set(_specula_baseline $<TARGET_OBJECTS:specula_glue>)
  if(TARGET specula_dispatch_main)
    list(APPEND _specula_baseline $<TARGET_OBJECTS:specula_dispatch_main>)
  endif()
  foreach(object ${_specula_sets})
    if(object MATCHES "_portable\\.o$")
      list(APPEND _specula_baseline ${object})
    endif()
  endforeach()
  add_test(NAME LaneSetsKeepAvx2OutOfTheBaselinePath
           COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_lane_isolation.py
                   --baseline ${_specula_baseline} --sets ${_specula_sets}
           COMMAND_EXPAND_LISTS)
  set_tests_properties(LaneSetsKeepAvx2OutOfTheBaselinePath PROPERTIES LABELS fast)
endif()

# ---- the Python module (python/) ----------------------------------------------------------------
# Built by default at top level when Python's development files and pybind11 (Debian's
# python3-pybind11) are found. Debian's numpy, pytest and dask are installed for /usr/bin/python3,
# so that is the interpreter unless Python3_EXECUTABLE names another (a python3 earlier on PATH,
# such as pyenv's, would lack them).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(PROJECT_IS_TOP_LEVEL AND Python3_Development.Module_FOUND AND pybind11_FOUND)
  set(_specula_python_default ON)
else()
  set(_specula_python_default OFF)
endif()
option(SPECULA_BUILD_PYTHON "Build the Python module specula (python/; needs pybind11)"
       ${_specula_python_default})
if(SPECULA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
