#!/usr/bin/env bash
# The .deb on a clean Debian 12: `debootstrap --variant=minbase bookworm` into a scratch root from
# Debian's mirror (SSV_DEB_MIRROR, default http://deb.debian.org/debian), `apt-get install` of the
# package there (its dependencies, and its recommended cmake and g++, from the mirror), then in
# the root: `ssv --version`, and examples/bullet_world configured with only the installed CMake
# package, built and run on the CGAL bunny (exit 0: both bodies at rest on the plane).
# Needs root (debootstrap, chroot) and the network. Usage: deb_chroot.sh ssv-toolkit_*.deb
# SSV_DEB_ROOT=DIR keeps the root in DIR (default: a temporary folder, removed afterwards).
set -euo pipefail
cd "$(dirname "$0")/../.."
deb=$(realpath "$1")
[ "$(id -u)" = 0 ] || { echo "deb_chroot: needs root" >&2; exit 1; }
command -v debootstrap >/dev/null || { echo "deb_chroot: needs debootstrap (apt-get install debootstrap)" >&2; exit 1; }
root=${SSV_DEB_ROOT:-$(mktemp -d /tmp/ssv-deb-root.XXXXXX)}
cleanup() {
  umount "$root/proc" 2>/dev/null || true
  if [ -z "${SSV_DEB_ROOT:-}" ]; then rm -rf "$root"; fi
}
trap cleanup EXIT
chmod 755 "$root"  # mktemp's 0700 would keep apt's _apt user out of the root
t0=$(date +%s)
step() { echo "deb_chroot: $1 ($(($(date +%s) - t0)) s)"; }

debootstrap --variant=minbase bookworm "$root" "${SSV_DEB_MIRROR:-http://deb.debian.org/debian}" \
  >"$root.debootstrap.log" 2>&1 || { tail -20 "$root.debootstrap.log"; exit 1; }
rm -f "$root.debootstrap.log"
step "debootstrap minbase bookworm"
mount -t proc proc "$root/proc"
cp "$deb" "$root/tmp/"
mkdir -p "$root/tmp/example"
cp examples/bullet_world/CMakeLists.txt examples/bullet_world/main.cpp "$root/tmp/example/"
cp data/meshes/bunny00.off "$root/tmp/"
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root \
            DEBIAN_FRONTEND=noninteractive "$@"; }
in_root apt-get update -q >/dev/null
in_root apt-get install -y -q "/tmp/$(basename "$deb")" >"$root/tmp/apt.log" 2>&1 ||
  { tail -30 "$root/tmp/apt.log"; exit 1; }
echo "deb_chroot: $(grep -c '^Setting up' "$root/tmp/apt.log") packages set up, root now $(du -smx "$root" | cut -f1) MiB"
step "apt-get install ./$(basename "$deb")"
in_root ssv --version
in_root cmake -S /tmp/example -B /tmp/example/build -DCMAKE_BUILD_TYPE=Release >/dev/null
in_root cmake --build /tmp/example/build -j"$(nproc)" >/dev/null
step "example built in the root"
in_root /tmp/example/build/bullet_world /tmp/bunny00.off
step "example ran in the root"
echo "deb_chroot: ok"
