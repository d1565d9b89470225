find_package(benchmark REQUIRED CONFIG)
find_library(SLEEF_LIBRARY sleef)
find_path(SLEEF_INCLUDE_DIR sleef.h)

# One program per bench/bench_*.cpp, dispatched like the command line (cmake/lane_sets.cmake):
# it measures the lane set the CPU gets, or the one SPECULA_LANES forces.
add_library(specula_bench_usage INTERFACE)
target_link_libraries(specula_bench_usage INTERFACE benchmark::benchmark)
target_compile_definitions(specula_bench_usage INTERFACE SPECULA_MODELS_DIR="${SPECULA_MODELS_DIR}")
if(SLEEF_LIBRARY AND SLEEF_INCLUDE_DIR)
  target_compile_definitions(specula_bench_usage INTERFACE SPECULA_HAVE_SLEEF=1)
  target_include_directories(specula_bench_usage INTERFACE ${SLEEF_INCLUDE_DIR})
  target_link_libraries(specula_bench_usage INTERFACE ${SLEEF_LIBRARY})
endif()
file(GLOB SPECULA_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(REMOVE_ITEM SPECULA_BENCHES ${CMAKE_CURRENT_SOURCE_DIR}/bench_llvmpipe.cpp)
foreach(src ${SPECULA_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  specula_add_dispatched_executable(${name} SOURCES ${src} LIBRARIES specula_bench_usage)
endforeach()

# The llvmpipe comparison (bench_llvmpipe.cpp, scripts/llvmpipe_matrix.py): only where OSMesa is
# installed (Debian: libosmesa6-dev).
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
endif()
if(OSMESA_FOUND)
  add_executable(bench_llvmpipe bench_llvmpipe.cpp)
  target_link_libraries(bench_llvmpipe PRIVATE specula_internal PkgConfig::OSMESA)
  # Equal work, not speed: every scene, light count, n and model of the matrix drawn small by both
  # sides must agree within 40 dB PSNR, with the same pixels covered.
  find_package(Python3 COMPONENTS Interpreter)
  if(SPECULA_BUILD_TESTS AND Python3_Interpreter_FOUND)
    add_test(NAME LlvmpipeComparisonDrawsTheSameImages
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/llvmpipe_matrix.py --check
                     --bin $<TARGET_FILE:bench_llvmpipe> --out ${CMAKE_CURRENT_BINARY_DIR}/llvmpipe-check.md)
    set_tests_properties(LlvmpipeComparisonDrawsTheSameImages PROPERTIES LABELS fast)
  endif()
else()
  message(STATUS "bench_llvmpipe skipped: OSMesa (pkg-config osmesa, libosmesa6-dev) not found")
endif()
