# TinyGLTF::TinyGLTF for the fuzz build: tinygltf and the stb image decoders it uses compiled from
# their headers with the library's sanitizer flags (Debian's libtinygltf.so is not instrumented).
# Debian: tiny_gltf.h (libtinygltf-dev), nlohmann/json.hpp (nlohmann-json3-dev), stb_image.h
# (libstb-dev, in /usr/include/stb).
find_path(SPECULA_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_path(SPECULA_NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)
add_library(specula_tinygltf_instrumented STATIC ${PROJECT_SOURCE_DIR}/fuzz/tinygltf_implementation.cpp)
target_include_directories(specula_tinygltf_instrumented SYSTEM PUBLIC ${SPECULA_STB_INCLUDE_DIR}
                           ${SPECULA_NLOHMANN_JSON_INCLUDE_DIR})
target_link_libraries(specula_tinygltf_instrumented PRIVATE specula_flags)
target_compile_options(specula_tinygltf_instrumented PRIVATE -w)  # third-party code
add_library(TinyGLTF::TinyGLTF ALIAS specula_tinygltf_instrumented)
