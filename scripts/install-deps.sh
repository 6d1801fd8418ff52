#!/usr/bin/env bash
# Installs every Debian 12 package that FeatureLines needs to build, test,
# generate its data set and render its pictures. Idempotent: when every
# package is already installed it only runs dpkg-query and returns.
set -euo pipefail

PACKAGES=(
  # build tools
  build-essential cmake ninja-build pkg-config git clang-format
  # ParaView 5.11 SDK with its own VTK, and what its CMake package needs
  paraview paraview-dev python3-paraview
  qtbase5-dev libqt5svg5-dev qttools5-dev qtxmlpatterns5-dev-tools
  libqt5x11extras5-dev libopenmpi-dev openmpi-bin libdouble-conversion-dev
  libutfcpp-dev libexpat1-dev liblz4-dev liblzma-dev zlib1g-dev libpng-dev
  libjpeg-dev libtiff-dev libfreetype-dev libglew-dev libgl2ps-dev
  libxml2-dev libx11-dev libgl-dev libprotobuf-dev protobuf-compiler
  libcgns-dev libhdf5-dev libnetcdf-dev libjsoncpp-dev libpugixml-dev
  # algorithms
  libeigen3-dev libsvm-dev libboost-graph-dev
  # tests
  libgtest-dev libgmock-dev googletest xvfb xauth
  # fuzz targets (libFuzzer, sanitizers) and readable sanitizer reports
  clang libclang-rt-14-dev llvm
  # rendering under Xvfb (GUI and image tests): Mesa's software OpenGL
  libgl1-mesa-dri
  # data set generation (gmsh with OpenCASCADE) and plots
  python3-gmsh python3-numpy python3-matplotlib
  # the localisation bound's nearest-point queries (scipy.spatial.cKDTree)
  python3-scipy
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
