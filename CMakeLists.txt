cmake_minimum_required(VERSION 3.22)
project(specula VERSION 0.1.0 LANGUAGES CXX)

# ---- options ------------------------------------------------------------------------------------
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set(_specula_default_simd avx2)
else()
  set(_specula_default_simd scalar)
endif()
set(SPECULA_SIMD ${_specula_default_simd} CACHE STRING "Lane implementation: avx2 or scalar")
set_property(CACHE SPECULA_SIMD PROPERTY STRINGS avx2 scalar)
if(NOT SPECULA_SIMD MATCHES "^(avx2|scalar)$")
  message(FATAL_ERROR "SPECULA_SIMD must be avx2 or scalar, not '${SPECULA_SIMD}'")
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

# Flags every specula target gets: warnings, no contraction (fma is written explicitly, so results
# do not depend on the optimiser; docs/design.md determinism), and the lane ISA.
add_library(specula_flags INTERFACE)
target_compile_features(specula_flags INTERFACE cxx_std_20)
target_compile_options(specula_flags INTERFACE -Wall -Wextra -Wshadow -ffp-contract=off)
if(SPECULA_WARNINGS_AS_ERRORS)
  target_compile_options(specula_flags INTERFACE -Werror)
endif()
if(SPECULA_SIMD STREQUAL "avx2")
  target_compile_options(specula_flags INTERFACE -mavx2 -mfma)
  target_compile_definitions(specula_flags INTERFACE SPECULA_SIMD_AVX2=1)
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
# One concept per file: every .cpp under shading/, scene/, raster/, renderer/ belongs to the library.
# Compiled once (position-independent, hidden visibility: only SPECULA_API symbols are exported)
# into a static and a shared library.
file(GLOB_RECURSE SPECULA_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/shading/*.cpp ${PROJECT_SOURCE_DIR}/scene/*.cpp
     ${PROJECT_SOURCE_DIR}/raster/*.cpp ${PROJECT_SOURCE_DIR}/renderer/*.cpp)
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/include/specula/version.h @ONLY)
add_library(specula_objects OBJECT ${SPECULA_SOURCES})
set_target_properties(specula_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(specula_objects
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(specula_objects PUBLIC glm::glm PRIVATE TinyGLTF::TinyGLTF PNG::PNG JPEG::JPEG specula_flags)
# The CPU check must run on CPUs without AVX: compile it for the baseline ISA.
set_source_files_properties(${PROJECT_SOURCE_DIR}/shading/cpu_support.cpp
                            PROPERTIES COMPILE_OPTIONS "-mno-avx;-mno-avx2;-mno-fma")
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
    add_library(specula STATIC $<TARGET_OBJECTS:specula_objects>)
  else()
    set(target specula_shared)
    add_library(specula_shared SHARED $<TARGET_OBJECTS:specula_objects>)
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

# Internal targets (apps, tests, bench) see the source tree and the same flags.
add_library(specula_internal INTERFACE)
target_include_directories(specula_internal INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(specula_internal INTERFACE specula specula_flags)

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
