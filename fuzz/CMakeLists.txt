# libFuzzer targets (docs/reliability.md), built when SPECULA_FUZZ is on, with clang and
# SPECULA_SANITIZE=address,undefined,fuzzer-no-link so that the library is instrumented too:
#   fuzz_gltf_load     specula::load_gltf on arbitrary bytes (.gltf JSON or .glb), then a 16 x 16
#                      render of what loads
#   fuzz_raster        a Scene built from arbitrary floats and indices, rendered at up to 64 x 64
#   fuzz_cosn          every cos^n method on arbitrary (x, n) against its contract
# Each target's seed corpus is written at build time by fuzz_make_corpus (the sample models'
# files and the malformed variants of tests/test_gltf_malformed.cpp, made in code); `ctest -L
# fuzz` replays each corpus and runs a fixed number of new inputs with a fixed seed.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SPECULA_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
if(NOT SPECULA_SANITIZE MATCHES "fuzzer-no-link")
  message(FATAL_ERROR "SPECULA_FUZZ needs -DSPECULA_SANITIZE=address,undefined,fuzzer-no-link (the library instrumented)")
endif()

set(SPECULA_FUZZ_RUNS 2000 CACHE STRING "New inputs each fuzz target runs in ctest, after its corpus")

foreach(target fuzz_gltf_load fuzz_raster fuzz_cosn)
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE specula_internal)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The corpus writer is an ordinary program (no libFuzzer main); it reuses the test glTF builder.
add_executable(fuzz_make_corpus ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE specula_internal)
target_compile_definitions(fuzz_make_corpus PRIVATE SPECULA_MODELS_DIR="${SPECULA_MODELS_DIR}")
set(SPECULA_FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_custom_command(OUTPUT ${SPECULA_FUZZ_CORPUS}/stamp
                   COMMAND fuzz_make_corpus ${SPECULA_FUZZ_CORPUS}
                   COMMAND ${CMAKE_COMMAND} -E touch ${SPECULA_FUZZ_CORPUS}/stamp
                   DEPENDS fuzz_make_corpus
                   COMMENT "Writing the fuzz seed corpora")
add_custom_target(fuzz_corpus ALL DEPENDS ${SPECULA_FUZZ_CORPUS}/stamp)

foreach(target fuzz_gltf_load fuzz_raster fuzz_cosn)
  # Replays the corpus, then SPECULA_FUZZ_RUNS new inputs from seed 1 (deterministic); new inputs
  # go to a scratch folder, so the seed corpus stays as written.
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/${target})
  add_test(NAME ${target}
           COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
                   sh -c "rm -rf '${scratch}' && mkdir -p '${scratch}' && exec '$<TARGET_FILE:${target}>' -seed=1 -runs=${SPECULA_FUZZ_RUNS} -max_len=65536 -rss_limit_mb=2048 -timeout=20 '${scratch}' '${SPECULA_FUZZ_CORPUS}/${target}'")
  set_tests_properties(${target} PROPERTIES LABELS "fuzz" TIMEOUT 600)
endforeach()
