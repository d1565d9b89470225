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
foreach(src ${SPECULA_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  specula_add_dispatched_executable(${name} SOURCES ${src} LIBRARIES specula_bench_usage)
endforeach()
