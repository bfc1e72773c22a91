#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and runs with, only when
# one is missing, so a second run costs nothing and needs no network.
set -euo pipefail
packages=(
  cmake g++ make pkg-config
  libfastrtps-dev fastddsgen libfastcdr-dev
  libeigen3-dev libyaml-cpp-dev libspdlog-dev
  googletest libgtest-dev libbenchmark-dev
  libzstd-dev liblz4-dev libsystemd-dev
  libcli11-dev nlohmann-json3-dev
  gnuplot-nox nodejs npm clang-format
  can-utils python3-can python3-yaml rt-tests
  libssl-dev openssl cyclonedds-dev cyclonedds-tools tcpdump iproute2 fastdds-tools
  dpkg-dev systemd-container
)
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
