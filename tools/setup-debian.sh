#!/usr/bin/env bash
# Installs every Debian 12 package collbing needs to build, test and render. Run as root.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends \
  cmake ninja-build g++ pkg-config git ca-certificates \
  libbox2d-dev libeigen3-dev libpugixml-dev libcli11-dev doctest-dev \
  libspdlog-dev libfmt-dev nlohmann-json3-dev \
  libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core \
  libbenchmark-dev gnuplot-nox librapidcheck-dev >/dev/null
echo "collbing: build dependencies installed"
