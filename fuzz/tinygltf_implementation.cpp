// tinygltf and the stb image decoder and writer it calls, compiled here for the instrumented fuzz
// build only (fuzz/tinygltf_instrumented.cmake), in tinygltf's default configuration, the one
// Debian's shared library is built with.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>
