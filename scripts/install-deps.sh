#!/usr/bin/env bash
# Installs, with apt-get, the Debian 12 packages specula needs to build, test and chart, but only
# those that are missing (so a second run does nothing and needs no network). Run as root.
set -euo pipefail

packages=(
  g++ cmake ninja-build pkg-config git
  libglm-dev libtinygltf-dev libopenimageio-dev libcli11-dev
  libpng-dev libjpeg62-turbo-dev  # glTF images (scene/image_decode.cpp)
  libbenchmark-dev libgtest-dev libsleef-dev
  libosmesa6-dev  # llvmpipe through OSMesa for bench/bench_llvmpipe.cpp
  python3 python3-numpy python3-matplotlib
  python3-dev python3-pybind11  # the Python module specula (python/)
  python3-pytest  # its tests, run by ctest
  python3-dask python3-distributed  # python3 -m specula.batch, frames as Dask tasks
  qemu-user  # emulates a CPU without AVX2 for tests/test_cpu_guard.cpp
  chromium   # opens report.html headless for tests/test_report_browser.cpp
  clang-14 libclang-rt-14-dev  # the fuzz build (fuzz/: libFuzzer, ASan, UBSan)
  nlohmann-json3-dev libstb-dev  # tinygltf compiled from its header in the fuzz build
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: missing packages and not root; run: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
