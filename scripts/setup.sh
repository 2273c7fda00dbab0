#!/usr/bin/env bash
# Installs the Debian 12 packages vmnav needs (only those missing), then
# configures and builds the project into build/. Idempotent; run as root or
# with sudo available.
#   scripts/setup.sh            install + configure + build
#   VMNAV_BUILD_DIR=dir ...     build somewhere else
#   VMNAV_CMAKE_ARGS="..."      extra CMake arguments
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${VMNAV_BUILD_DIR:-$here/build}"

packages=(
  build-essential cmake ninja-build pkg-config git
  libvisp-dev visp-images-data
  libopencv-dev libopencv-contrib-dev
  libeigen3-dev libboost-graph-dev
  libode-dev libosmesa6-dev libgl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev nlohmann-json3-dev
  gnuplot-nox graphviz doxygen
)
# ROS 1 (Noetic's core) from Debian 12's own packages, for the nodes in ros/
# (built when found, VMNAV_BUILD_ROS); installed without recommends (which pull
# in a desktop's worth of GUI tools).
ros_packages=(
  ros-core-dev librosbag-dev
  libstd-msgs-dev libstd-srvs-dev libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev
  libcv-bridge-dev libimage-transport-dev
  python3-rospy python3-rostopic python3-std-msgs python3-std-srvs python3-sensor-msgs python3-nav-msgs
  python3-geometry-msgs python3-rosbag
)
# Slurm on one node, for the cluster test of the trial campaigns
# (test/cluster/, scripts/slurm/); also without recommends.
ros_packages+=(slurm-wlm munge)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
ros_missing=()
for p in "${ros_packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    ros_missing+=("$p")
  fi
done
if [ $(( ${#missing[@]} + ${#ros_missing[@]} )) -gt 0 ]; then
  echo "setup: installing $(( ${#missing[@]} + ${#ros_missing[@]} )) missing package(s): ${missing[*]} ${ros_missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  if [ ${#missing[@]} -gt 0 ]; then
    $SUDO apt-get install -y -q "${missing[@]}"
  fi
  if [ ${#ros_missing[@]} -gt 0 ]; then
    $SUDO apt-get install -y -q --no-install-recommends "${ros_missing[@]}"
  fi
else
  echo "setup: all packages present" >&2
fi

jobs="$(nproc 2>/dev/null || echo 2)"
# shellcheck disable=SC2086
cmake -S "$here" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release ${VMNAV_CMAKE_ARGS:-}
cmake --build "$build_dir" -j "$jobs"
echo "setup: built into $build_dir" >&2
