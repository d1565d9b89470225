# Two programs that use specula as an installed package, as an embedder's project would:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<specula's install prefix>
#   cmake --build build-examples
# SPECULA_EXAMPLES_STATIC=ON links the static library instead of the shared one.
cmake_minimum_required(VERSION 3.22)
project(specula_examples LANGUAGES CXX)

find_package(specula 0.1 CONFIG REQUIRED)
option(SPECULA_EXAMPLES_STATIC "Link specula::specula_static instead of specula::specula" OFF)
if(SPECULA_EXAMPLES_STATIC)
  set(specula_library specula::specula_static)
else()
  set(specula_library specula::specula)
endif()

add_executable(scene_in_code scene_in_code/main.cpp)
target_link_libraries(scene_in_code PRIVATE ${specula_library})
add_executable(load_gltf load_gltf/main.cpp)
target_link_libraries(load_gltf PRIVATE ${specula_library})
