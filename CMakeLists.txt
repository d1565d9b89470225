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
option(SPECULA_BUILD_TESTS "Build the GoogleTest suite (run by ctest)" ON)
option(SPECULA_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(SPECULA_BUILD_APPS "Build the specula command line (needs OpenImageIO, CLI11)" ON)
set(SPECULA_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(SPECULA_WARNINGS_AS_ERRORS "Build specula's own targets with -Werror" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Flags every specula target gets: warnings, no contraction (fma is written explicitly, so results
# do not depend on the optimiser; DESIGN.md determinism), and the lane ISA.
add_library(specula_flags INTERFACE)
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
find_package(glm REQUIRED CONFIG)
find_package(TinyGLTF REQUIRED CONFIG)
find_package(Threads REQUIRED)

# ---- the library --------------------------------------------------------------------------------
# One concept per file: every .cpp under shading/, scene/, raster/, renderer/ belongs to the library.
file(GLOB_RECURSE SPECULA_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/shading/*.cpp ${PROJECT_SOURCE_DIR}/scene/*.cpp
     ${PROJECT_SOURCE_DIR}/raster/*.cpp ${PROJECT_SOURCE_DIR}/renderer/*.cpp)
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/include/specula/version.h @ONLY)
add_library(specula STATIC ${SPECULA_SOURCES})
add_library(specula::specula ALIAS specula)
target_include_directories(specula
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(specula PUBLIC glm::glm Threads::Threads
                              PRIVATE TinyGLTF::TinyGLTF $<BUILD_INTERFACE:specula_flags>)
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

# Internal targets (apps, tests, bench) see the source tree and the same flags.
add_library(specula_internal INTERFACE)
target_include_directories(specula_internal INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(specula_internal INTERFACE specula specula_flags)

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
