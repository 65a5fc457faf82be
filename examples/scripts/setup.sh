#!/usr/bin/env bash
# Installs everything SSV Toolkit needs on Debian 12 (idempotent), builds the thread-safe Bullet
# (examples/scripts/build_bullet.sh, cached), then unpacks the CGAL demo
# meshes into data/meshes and installs the Khronos glTF validator into tests/tools/.
# Runs as root, or through sudo when not root.
set -euo pipefail
cd "$(dirname "$0")/../.."

SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi

PACKAGES=(
  cmake g++ make pkg-config ca-certificates
  libeigen3-dev libbullet-dev libbullet-extras-dev libtinygltf-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libtbb-dev libnanoflann-dev libcli11-dev
  libglfw3-dev libimgui-dev libstb-dev libgl-dev libgl1-mesa-dri libglx-mesa0 xvfb xauth
  libcgal-demo python3 python3-matplotlib
  clang libclang-rt-14-dev libmujoco-dev libassimp-dev assimp-testmodels
  dpkg-dev debian-archive-keyring ninja-build ccache debootstrap
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-distributed
  python3-setuptools python3-pip python3-venv
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ! command -v npm >/dev/null 2>&1; then missing+=(nodejs npm); fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Thread-safe Bullet 3.24 from Debian's source package (-DSSV_BULLET=source, the default),
# built once per version into ${XDG_CACHE_HOME:-$HOME/.cache}/ssv/bullet/ (outside the clone,
# so a fresh clone reuses it; a second run returns at once).
bash examples/scripts/build_bullet.sh >/dev/null

# Real meshes from Debian's libcgal-demo (never committed).
if [ ! -f data/meshes/bunny00.off ]; then
  echo "setup: unpacking CGAL demo meshes into data/meshes" >&2
  mkdir -p data
  tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C . data/meshes
fi

# Khronos glTF validator (npm package gltf-validator) for the export tests.
if [ ! -f tests/tools/node_modules/gltf-validator/package.json ]; then
  echo "setup: installing gltf-validator into tests/tools/" >&2
  (cd tests/tools && npm install --no-audit --no-fund --loglevel=error >/dev/null)
fi
