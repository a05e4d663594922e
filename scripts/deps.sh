#!/usr/bin/env bash
# Installs the Debian 12 packages whiskerbench needs, only those that are missing.
# Without recommends: libpcl-dev would otherwise bring a desktop's worth of VTK/Qt.
set -euo pipefail
packages=(build-essential cmake pkg-config libbullet-dev libeigen3-dev libcli11-dev nlohmann-json3-dev
          libssl-dev zlib1g-dev libzstd-dev liblz4-dev libgtest-dev libbenchmark-dev
          libboost-dev libpcl-dev libceres-dev libosmesa6-dev libpng-dev)
# --tests: also what the test suite's independent checks use (npm MCAP/CDR
# readers on Node.js, numpy for the metrics cross-check) and the engines the
# distributed tests shard a study on (GNU parallel; Slurm with munge).
if [[ "${1:-}" == "--tests" ]]; then
  packages+=(python3-numpy parallel slurmctld slurmd slurm-client munge)
  command -v node >/dev/null 2>&1 || packages+=(nodejs npm)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing Debian packages: ${missing[*]}"
  sudo=""
  [[ $(id -u) -ne 0 ]] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
