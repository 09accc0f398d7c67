#!/usr/bin/env bash
# Installs the Debian 12 packages cfebi needs, only those that are missing.
set -euo pipefail
packages=(cmake make g++ libeigen3-dev libxsimd-dev catch2 libbenchmark-dev
          nlohmann-json3-dev libsuitesparse-dev python3 python3-mpmath
          pybind11-dev python3-dev python3-numpy python3-xarray python3-netcdf4 python3-pytest
          python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all packages present"
fi
