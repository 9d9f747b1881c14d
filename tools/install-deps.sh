#!/usr/bin/env bash
# Installs musco's build and test dependencies from Debian 12's archive.
# Idempotent: installs only what is missing. Works as root or through sudo.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libsimbody-dev coinor-libipopt-dev libscotch-dev libeigen3-dev libsundials-dev
  libpugixml-dev libcli11-dev libfmt-dev libtomlplusplus-dev nlohmann-json3-dev
  libgtest-dev googletest
  # The Python package (python/, docs/python.md), built for and tested with Debian's
  # /usr/bin/python3, the interpreter these packages install for.
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-matplotlib
  # OpenBLAS for libblas.so.3/liblapack.so.3 (Debian's alternatives pick it over the reference
  # BLAS, which is the default): MUMPS spends about half of Ipopt's time in dgemm, and the
  # rajagopal80 study solves in 1.1 s instead of 1.7 s. The serial build: musco runs its own
  # worker threads, and BLAS threads on top of them would oversubscribe the cores (measured: the
  # pthread build makes the rajagopal80 inverse slower, 0.88 s against 0.71 s, 5 interleaved runs).
  libopenblas0-serial
  # Headless Chromium renders `musco report`'s HTML page in the test suite (and a font for it);
  # librsvg's rsvg-convert draws its figures as PNGs (`musco report --png`).
  chromium fonts-dejavu-core librsvg2-bin
  # Slurm and MUNGE: `musco batch --slurm` is tested against a real one-node cluster on
  # localhost (tests/batch/slurm_array_test.py starts and stops the daemons itself).
  slurm-wlm munge
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi
if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
echo "install-deps: installing ${missing[*]}"
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
# --no-install-recommends: libsundials-dev would otherwise pull ~600 MB of MPI/PETSc extras.
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
