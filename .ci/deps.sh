#!/usr/bin/env bash
# Installs the Debian packages this project needs, if any are missing.
# Runs apt-get as root, or through sudo for a normal user.
set -euo pipefail
packages=(g++ cmake make pkg-config libode-dev libeigen3-dev libboost-dev
          libboost-program-options-dev libgtest-dev gnuplot-nox chromium valgrind
          help2man man-db clang libonnx-dev libprotobuf-dev parallel openssh-server openssh-client
          slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm (the ONNX Runtime tests install onnxruntime-node with it at build
# time): Debian's nodejs and npm, unless a node with npm is there already.
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
