find_package(PkgConfig REQUIRED)
# find_package(OpenImageIO CONFIG) is broken on Debian 12 (its exported targets name files the
# -dev package does not ship); pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(CLI11 REQUIRED CONFIG)
find_package(benchmark REQUIRED CONFIG)
find_library(SLEEF_LIBRARY sleef)
find_path(SLEEF_INCLUDE_DIR sleef.h)

# Every .cpp in apps/ is part of the command line; subcommands register themselves (command.h).
file(GLOB SPECULA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(specula_cli ${SPECULA_APP_SOURCES})
set_target_properties(specula_cli PROPERTIES OUTPUT_NAME specula)
# The CPU check must run on CPUs without AVX.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cpu_guard.cpp
                            PROPERTIES COMPILE_OPTIONS "-mno-avx;-mno-avx2;-mno-fma")
target_link_libraries(specula_cli PRIVATE specula_internal PkgConfig::OIIO CLI11::CLI11
                                          benchmark::benchmark)
if(SLEEF_LIBRARY AND SLEEF_INCLUDE_DIR)
  target_compile_definitions(specula_cli PRIVATE SPECULA_HAVE_SLEEF=1)
  target_include_directories(specula_cli PRIVATE ${SLEEF_INCLUDE_DIR})
  target_link_libraries(specula_cli PRIVATE ${SLEEF_LIBRARY})
endif()
# glibc's vector math library: the libmvec powf peer of `specula cosn bench` (AVX2 build only).
if(SPECULA_SIMD STREQUAL "avx2")
  target_link_libraries(specula_cli PRIVATE mvec)
endif()

# Chart scripts run by the CLI (apps/python_script.h finds them in <bin>/../share/specula).
file(GLOB SPECULA_CHART_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/plot_*.py)
foreach(script ${SPECULA_CHART_SCRIPTS})
  get_filename_component(name ${script} NAME)
  configure_file(${script} ${PROJECT_BINARY_DIR}/share/specula/${name} COPYONLY)
endforeach()
