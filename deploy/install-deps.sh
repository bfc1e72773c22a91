#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs, only when one is missing, so a second run
# costs nothing and needs no network.
#   install-deps.sh --for demo    what the programs build and run with (deploy/demo.sh)
#   install-deps.sh [--for tests] that, and what the test suite and benchmarks use (deploy/test.sh)
set -euo pipefail
purpose=tests
if [[ ${1:-} == --for ]]; then
  purpose=${2:?--for needs demo or tests}
elif [[ -n ${1:-} ]]; then
  echo "usage: $0 [--for demo|tests]" >&2
  exit 2
fi
[[ $purpose == demo || $purpose == tests ]] || { echo "$0: --for demo or --for tests, not '$purpose'" >&2; exit 2; }
# Build and run: the compiler, Fast DDS and the libraries the programs link, gnuplot for plots,
# websocketpp on standalone asio (servo-foxglove; header-only).
packages=(
  cmake g++ make pkg-config
  libfastrtps-dev fastddsgen libfastcdr-dev
  libeigen3-dev libyaml-cpp-dev libspdlog-dev
  libzstd-dev liblz4-dev zlib1g-dev libsystemd-dev libssl-dev
  libcli11-dev nlohmann-json3-dev libwebsocketpp-dev libasio-dev
  gnuplot-nox
)
# Tests and benchmarks: gtest and google-benchmark, the Node MCAP and live-view checks, the style check, the
# CAN tools, the DDS Security certificates, Cyclone DDS, packet capture, the package and the
# systemd sandbox.
if [[ $purpose == tests ]]; then
  packages+=(
    googletest libgtest-dev libbenchmark-dev
    nodejs npm clang-format
    can-utils python3-can python3-yaml rt-tests
    openssl cyclonedds-dev cyclonedds-tools tcpdump iproute2 fastdds-tools
    dpkg-dev systemd-container debootstrap
  )
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# nodejs/npm may come from elsewhere than Debian (the machine image has them).
if command -v node >/dev/null && command -v npm >/dev/null; then
  filtered=()
  for p in "${missing[@]}"; do [[ $p == nodejs || $p == npm ]] || filtered+=("$p"); done
  missing=("${filtered[@]}")
fi
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  sudo_cmd=""
  [[ $(id -u) -eq 0 ]] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
