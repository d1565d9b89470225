find_package(benchmark REQUIRED CONFIG)
find_library(SLEEF_LIBRARY sleef)
find_path(SLEEF_INCLUDE_DIR sleef.h)

# The Khronos glTF sample models that bench_gltf_import reads: the cache variable
# tests/CMakeLists.txt declares, declared here too for builds without the tests.
if(IS_DIRECTORY "${PROJECT_SOURCE_DIR}/../shared/models")
  set(SPECULA_DEFAULT_MODELS_DIR "${PROJECT_SOURCE_DIR}/../shared/models")
else()
  set(SPECULA_DEFAULT_MODELS_DIR "")
endif()
set(SPECULA_MODELS_DIR "${SPECULA_DEFAULT_MODELS_DIR}" CACHE PATH
    "Folder of the Khronos glTF sample models (<Model>/glTF/<Model>.gltf); empty: tests that need them skip")

# One program per bench/bench_*.cpp.
file(GLOB SPECULA_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${SPECULA_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE specula_internal benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE SPECULA_MODELS_DIR="${SPECULA_MODELS_DIR}")
  if(SLEEF_LIBRARY AND SLEEF_INCLUDE_DIR)
    target_compile_definitions(${name} PRIVATE SPECULA_HAVE_SLEEF=1)
    target_include_directories(${name} PRIVATE ${SLEEF_INCLUDE_DIR})
    target_link_libraries(${name} PRIVATE ${SLEEF_LIBRARY})
  endif()
endforeach()
