#!/usr/bin/env bash
# Glue between ctest and the real systemd:
#
#   run_in_sandbox.sh package BUILD_DIR PACKAGE_DIR   builds servo_<version>_amd64.deb
#   run_in_sandbox.sh MODE SANDBOX PACKAGE_DIR [MCAP_NODE_DIR]
#                                                     boots a throwaway systemd container
#                                                     (SANDBOX, systemd-sandbox) and runs
#                                                     inside.sh MODE there
#
# Exits 77 (ctest: skipped) where the sandbox cannot run: not root, or no systemd-nspawn.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mode=${1:?mode}

if [[ $mode == package ]]; then
  build=${2:?build dir}
  out=${3:?package dir}
  rm -rf "$out"
  BUILD_DIR=$build PACKAGE_DIR=$out JOBS=${JOBS:-2} bash "$root/deploy/package.sh" | tail -1
  deb=$(ls "$out"/servo_*.deb)
  dpkg-deb --info "$deb" | sed -n '/Package:/,$p'
  dpkg-deb --contents "$deb" | awk '{print $6}' | grep -E '^\./(usr/bin|etc/servo/servo.env|lib/systemd|usr/lib/sysusers)' 
  exit 0
fi

sandbox=${2:?sandbox}
packages=$(realpath -m "${3:?package dir}")
node_dir=${4:+$(realpath -m "$4")}
if [[ $(id -u) -ne 0 ]]; then echo "SKIP: the systemd sandbox needs root"; exit 77; fi
if ! command -v systemd-nspawn >/dev/null; then
  echo "SKIP: systemd-nspawn missing (apt-get install systemd-container)"
  exit 77
fi
[[ -x $sandbox ]] || { echo "FAIL: no systemd sandbox at $sandbox"; exit 1; }
deb=$(ls "$packages"/servo_*.deb 2>/dev/null | head -1)
[[ -n $deb ]] || { echo "FAIL: no package in $packages (the systemd.package test makes it)"; exit 1; }
# What lies under /tmp is gone inside but for the current directory and the
# shares: a checkout under /tmp (a clean-clone CI run) needs its units shared.
shares=(--share "$packages" --share "$root/deploy/systemd")
[[ -z $node_dir ]] || shares+=(--share "$node_dir")
cd "$here"
exec "$sandbox" --timeout "${SANDBOX_TIMEOUT:-240}" "${shares[@]}" -- \
  bash "$here/inside.sh" "$mode" "$deb" "$node_dir"
