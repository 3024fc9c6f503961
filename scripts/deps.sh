#!/usr/bin/env bash
# Installs what crackle needs from Debian 12's packages, if anything is missing.
#   scripts/deps.sh          what building and running crackle needs (ffmpeg: `crackle view --movie`)
#   scripts/deps.sh --test   and what the tests need besides: clang 14 with its sanitizer and
#                            libFuzzer runtimes and LLVM's OpenMP (scripts/sanitize.sh), and
#                            ParaView 5.11's pvpython under Xvfb (tests/view: ParaView as the client)
set -euo pipefail
pkgs=(g++ cmake ninja-build pkg-config libboost-dev libboost-program-options-dev
      libboost-filesystem-dev libyaml-cpp-dev libhdf5-dev doctest-dev libgmsh-dev nlohmann-json3-dev
      libfftw3-dev libmseed-dev libhwy-dev libmetis-dev python3-numpy python3-matplotlib python3-h5py ffmpeg)
if [ "${1:-}" = "--test" ]; then
  pkgs+=(clang libclang-rt-14-dev libomp-14-dev llvm-14)  # llvm-14: llvm-symbolizer, for readable reports
  pkgs+=(python3-paraview xvfb xauth)                      # xauth: xvfb-run needs it
  pkgs+=(python3-yaml)                                     # tests/gold/gold.py reads the gold files
  pkgs+=(slurm-wlm munge)                                  # tests/verification/slurm_real.py: a real Slurm
  pkgs+=(libopenmpi-dev openmpi-bin libhdf5-openmpi-dev)   # the test build is the MPI build (tests/mpi)
  pkgs+=(clang-format)                                     # tests/style: the tree matches .clang-format
fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
