#!/usr/bin/env bash
# Installs, from Debian 12's own archive, the packages ttql-certify needs.
#   setup.sh            everything to build and run every test (Catch2, Coq, coq-interval,
#                       gnuplot, Python, Chromium for the report's browser test, Open MPI
#                       with Boost.MPI for campaigns under mpirun, and Slurm with munge for
#                       the campaign test under a single-node Slurm the test starts itself)
#   setup.sh --minimal  only what building and running ttql-certify needs
# Idempotent: packages already present are not touched, and apt is not called at all then.
set -euo pipefail
minimal=(
  build-essential cmake pkg-config
  libeigen3-dev libboost-dev libgmp-dev libmpfr-dev libmpfi-dev libflint-dev
  nlohmann-json3-dev rapidjson-dev libcli11-dev libssl-dev
)
full=(
  catch2
  coq libcoq-interval time gnuplot-nox
  python3-numpy python3-scipy python3-setuptools python3-pip python3-venv
  chromium
  openmpi-bin libopenmpi-dev libboost-mpi-dev
  slurm-wlm munge
)
case ${1:-} in
  --minimal) packages=("${minimal[@]}") ;;
  "") packages=("${minimal[@]}" "${full[@]}") ;;
  *) echo "usage: setup.sh [--minimal]" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
else
  echo "setup: all packages present" >&2
fi
