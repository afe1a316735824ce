#!/usr/bin/env bash
# Installs every dependency from Debian (only what is missing) and builds the
# SDK, tools, tests and benchmarks into build/. Safe to run again: it is quick
# when everything is present and rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache git
  libtorch-dev libgloo-dev libopenblas0-openmp libopenblas-openmp-dev libdnnl-dev
  python3 python3-torch python3-numpy python3-lmdb python3-venv python3-pip python3-setuptools python3-wheel
  libsndfile1-dev libsamplerate0-dev libzip-dev
  nlohmann-json3-dev libvalijson-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libglm-dev libtinygltf-dev libstb-dev libglfw3-dev libimgui-dev libosmesa6-dev libopenal-dev
  xvfb xauth
  libespeak-ng-dev espeak-ng-data espeak-ng
  nodejs
  mono-mcs mono-runtime libmono-system-core4.0-cil
  blender
  clang libclang-rt-dev
)
# Debian's nodejs ships npm separately; NodeSource's includes it.
command -v npm >/dev/null || PACKAGES+=(npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Debian's libtorch calls the generic BLAS; make sure it resolves to OpenBLAS
# (reference BLAS is 30-50x slower).
blas_alt=libblas.so.3-x86_64-linux-gnu
openblas=/usr/lib/x86_64-linux-gnu/openblas-openmp/libblas.so.3
if [[ -e $openblas ]] && [[ "$(readlink -f /etc/alternatives/$blas_alt 2>/dev/null)" != "$openblas" ]]; then
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO update-alternatives --set $blas_alt $openblas >/dev/null
fi

# The Khronos glTF-Validator the plugin tests run on every export, into the
# git-ignored tools/node_modules (pinned; npm only, no global install).
GLTF_VALIDATOR=gltf-validator@2.0.0-dev.3.10
if [[ ! -f tools/node_modules/gltf-validator/package.json ]]; then
  echo "setup: installing $GLTF_VALIDATOR"
  npm install --prefix tools --no-save --no-package-lock --no-audit --no-fund "$GLTF_VALIDATOR" >/dev/null
fi

BUILD_DIR=${C2G2_BUILD_DIR:-build}
if [[ ! -f $BUILD_DIR/CMakeCache.txt || ! -f $BUILD_DIR/build.ninja ]]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release ${C2G2_CMAKE_ARGS:-}
fi
cmake --build "$BUILD_DIR" --parallel "$(nproc)"
