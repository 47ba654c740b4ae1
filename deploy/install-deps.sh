#!/usr/bin/env bash
# Installs every Debian 12 package NetReyes needs to build, test and run.
# Idempotent: installs only what is missing. Run as root (or with sudo).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libopenimageio-dev openimageio-tools libopenexr-dev libimath-dev libtiff-dev libpng-dev libdeflate-dev libisal-dev
  libglm-dev libtbb-dev libcli11-dev libfmt-dev libmcpp-dev
  libgtest-dev libgmock-dev libosd-dev
  libzmq3-dev cppzmq-dev libsodium-dev libprotobuf-dev protobuf-compiler zlib1g-dev
  clang libclang-rt-14-dev valgrind strace
  slurm-wlm munge iproute2
  python3 python3-numpy python3-yaml python3-zmq python3-openimageio python3-matplotlib
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
