#!/usr/bin/env bash
# Installs the Debian 12 packages polymtsp needs. Idempotent; run as root (or with sudo available).
set -euo pipefail
PKGS=(build-essential cmake ninja-build pkg-config libgeos-dev nlohmann-json3-dev libcli11-dev
      libfmt-dev libcairo2-dev libgtest-dev libgmock-dev libbenchmark-dev libyaml-cpp-dev libpng-dev libssl-dev
      python3 python3-yaml python3-jsonschema
      python3-dev pybind11-dev python3-pybind11 python3-pytest python3-numpy chromium)
# --ci adds the tools of the sanitizer and fuzzing jobs (clang with libFuzzer and sanitizer runtimes)
# and of the Slurm campaign (scripts/slurm_smoke.sh: slurm-wlm, munge).
# --docs adds gnuplot for the figures of docs/PERFORMANCE.md (scripts/growth.sh).
if [ "${1:-}" = "--ci" ]; then PKGS+=(clang libclang-rt-14-dev slurm-wlm munge); fi
if [ "${1:-}" = "--docs" ]; then PKGS+=(gnuplot-nox); fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
