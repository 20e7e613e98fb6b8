#!/usr/bin/env bash
# Installs, on Debian 12, every package Seamster needs to build, test and run. Installs only what is
# missing, so a second run costs a second. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-charts-dev libgl-dev libglx-mesa0 libgl1-mesa-dri
  libcgal-dev libfcl-dev libassimp-dev libeigen3-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev libpng-dev
  xvfb xauth python3 python3-jsonschema gnuplot-nox
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "Installing: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
