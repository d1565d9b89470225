find_package(PkgConfig REQUIRED)
# find_package(OpenImageIO CONFIG) is broken on Debian 12 (its exported targets name files the
# -dev package does not ship); pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(CLI11 REQUIRED CONFIG)
find_package(benchmark REQUIRED CONFIG)
find_library(SLEEF_LIBRARY sleef)
find_path(SLEEF_INCLUDE_DIR sleef.h)

# Every .cpp in apps/ is part of the command line; subcommands register themselves (command.h).
# The whole command line runs per lane set (cmake/lane_sets.cmake): a baseline main chooses the
# set from the CPU (or SPECULA_LANES), so the one binary runs on every x86-64.
file(GLOB SPECULA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(specula_cli_usage INTERFACE)
target_link_libraries(specula_cli_usage INTERFACE PkgConfig::OIIO CLI11::CLI11 benchmark::benchmark)
if(SLEEF_LIBRARY AND SLEEF_INCLUDE_DIR)
  target_compile_definitions(specula_cli_usage INTERFACE SPECULA_HAVE_SLEEF=1)
  target_include_directories(specula_cli_usage INTERFACE ${SLEEF_INCLUDE_DIR})
  target_link_libraries(specula_cli_usage INTERFACE ${SLEEF_LIBRARY})
endif()
# glibc's vector math library: the libmvec powf peer of `specula cosn bench` (AVX2 lanes only).
if("avx2" IN_LIST SPECULA_LANE_SETS)
  target_link_libraries(specula_cli_usage INTERFACE mvec)
endif()
specula_add_dispatched_executable(specula_cli OUTPUT_NAME specula SOURCES ${SPECULA_APP_SOURCES}
                                  LIBRARIES specula_cli_usage)

# Chart scripts run by the CLI (apps/python_script.h finds them in <bin>/../share/specula).
file(GLOB SPECULA_CHART_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/plot_*.py)
foreach(script ${SPECULA_CHART_SCRIPTS})
  get_filename_component(name ${script} NAME)
  configure_file(${script} ${PROJECT_BINARY_DIR}/share/specula/${name} COPYONLY)
endforeach()
