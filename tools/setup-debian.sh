#!/usr/bin/env bash
# Installs every Debian 12 package collbing needs to build, test and render. Run as root.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
# ffmpeg: --video; libcpp-httplib-dev: collbing view / run --serve; chromium, chromium-driver and
# python3-selenium: the viewer's browser tests (tests/browser); librapidcheck-dev: the DEMiR-CF
# protocol checker (tests/core).
apt-get install -y -qq --no-install-recommends \
  cmake ninja-build g++ pkg-config git ca-certificates \
  libbox2d-dev libeigen3-dev libpugixml-dev libcli11-dev doctest-dev \
  libspdlog-dev libfmt-dev nlohmann-json3-dev \
  libosmesa6-dev libpng-dev libfreetype-dev fonts-dejavu-core \
  libbenchmark-dev gnuplot-nox librapidcheck-dev \
  libcpp-httplib-dev ffmpeg chromium chromium-driver python3-selenium >/dev/null
# A single-node Slurm for tools/test-slurm.sh (CI's last step), which starts and stops the
# daemons itself; no service needs to run.
apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
# clang and its libFuzzer/sanitizer runtimes: tools/run-fuzzers.sh (docs/fuzzing.md).
apt-get install -y -qq --no-install-recommends clang-14 libclang-rt-14-dev >/dev/null
echo "collbing: build dependencies installed"
