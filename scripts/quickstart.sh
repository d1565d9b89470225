#!/usr/bin/env bash
# The README's two Quick start commands.
#   scripts/quickstart.sh demo   install what is missing, build Release, run the main job
#   scripts/quickstart.sh test   install what is missing, build the CI configurations (Release
#                                with both lane sets, whose ctest runs every test once per set;
#                                ASan+UBSan with the AVX2 set; TSan on the threaded tests; the
#                                fuzz targets) and run ctest in each
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)

bash scripts/install-deps.sh

configure_and_build() {  # dir, cmake args...
  local dir=$1
  shift
  cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
}

case "${1:-}" in
  demo)
    configure_and_build build -DCMAKE_BUILD_TYPE=Release -DSPECULA_BUILD_TESTS=OFF
    mkdir -p out
    build/bin/specula render default -o out/default.png
    echo "$root/out/default.png"
    ;;
  test)
    configure_and_build build-release -DCMAKE_BUILD_TYPE=Release -DSPECULA_SIMD=dispatch \
      -DSPECULA_WARNINGS_AS_ERRORS=ON
    ctest --test-dir build-release --output-on-failure -j "$jobs"
    # No SPECULA_WARNINGS_AS_ERRORS here: in code the sanitizers instrument GCC 12 reports false
    # positives (-Wmaybe-uninitialized inside std::function, -Wmismatched-new-delete on a test's
    # malloc-based operator new) that the Release build does not.
    configure_and_build build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPECULA_SIMD=avx2 \
      -DSPECULA_BUILD_BENCH=OFF -DSPECULA_SANITIZE=address,undefined
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      ctest --test-dir build-asan --output-on-failure -j "$jobs"
    # ThreadSanitizer on the library and the tests labelled `threads` only (docs/reliability.md).
    cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPECULA_SIMD=avx2 \
      -DSPECULA_SANITIZE=thread \
      -DSPECULA_BUILD_APPS=OFF -DSPECULA_BUILD_BENCH=OFF -DSPECULA_BUILD_PYTHON=OFF >/dev/null
    cmake --build build-tsan -j "$jobs" --target test_public_renderer test_render_cli test_gltf_render
    TSAN_OPTIONS=halt_on_error=1 ctest --test-dir build-tsan --output-on-failure -j "$jobs" -L threads
    # The libFuzzer targets (fuzz/), built with clang: each replays its seed corpus, then runs a
    # fixed number of new inputs from a fixed seed.
    cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DSPECULA_SIMD=avx2 -DSPECULA_FUZZ=ON -DSPECULA_SANITIZE=address,undefined,fuzzer-no-link \
      -DSPECULA_BUILD_TESTS=OFF \
      -DSPECULA_BUILD_APPS=OFF -DSPECULA_BUILD_BENCH=OFF -DSPECULA_BUILD_PYTHON=OFF \
      -DSPECULA_INSTALL=OFF >/dev/null
    cmake --build build-fuzz -j "$jobs" --target fuzz_gltf_load fuzz_raster fuzz_cosn fuzz_corpus
    ctest --test-dir build-fuzz --output-on-failure -j "$jobs" -L fuzz
    ;;
  *)
    echo "usage: scripts/quickstart.sh demo|test" >&2
    exit 2
    ;;
esac
