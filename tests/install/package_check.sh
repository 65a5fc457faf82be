#!/usr/bin/env bash
# The installed package, checked against a complete build folder BUILD (default build/):
#   1. `cmake --install` into a temporary prefix, then the prefix is MOVED elsewhere (an
#      installation must not depend on where it was installed); no installed file names the
#      build folder, the source tree or the first prefix (the source tree may appear in binaries
#      only as the bare data-folder literal of ssv::scenes' mesh look-up);
#   2. the moved `ssv --version` prints the toolkit, format and Bullet lines;
#   3. the pkg-config files resolve inside the moved prefix (with the source Bullet, -DSSV_BULLET=
#      source, its static libraries and headers under lib/ssv/bullet and include/ssv/bullet too);
#   4. examples/bullet_world, configured out of tree against the moved prefix with nothing but
#      find_package(SSVToolkit CONFIG REQUIRED), builds and runs on the CGAL bunny: exit 0 (both
#      bodies at rest on the plane) and a rest height line per body;
#   5. `cpack -G DEB`: the control fields (package, version, the -dev dependencies a consumer
#      needs and the shared libraries dpkg-shlibdeps found; libbullet-dev only with the system
#      Bullet) and the file list.
# SSV_DEB_CHROOT=1 then runs tests/install/deb_chroot.sh on the .deb (a clean Debian 12 root).
# Prints the time of every step.
set -euo pipefail
cd "$(dirname "$0")/../.."
SRC=$(pwd -P)
BUILD=$(cd "${1:-build}" && pwd -P)
JOBS=${SSV_JOBS:-$(nproc)}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
t0=$(date +%s)
step() { echo "package_check: $1 ($(($(date +%s) - t0)) s)"; }
fail() { echo "package_check: FAIL: $*" >&2; exit 1; }

# The Bullet build of BUILD (-DSSV_BULLET=source: shipped inside the package; system: libbullet-dev).
BULLET=$(sed -n 's/^SSV_BULLET:[A-Z]*=//p' "$BUILD/CMakeCache.txt")
[ "$BULLET" = source ] || [ "$BULLET" = system ] || fail "$BUILD/CMakeCache.txt: no SSV_BULLET"

# 1. install, move, scan for absolute paths.
cmake --install "$BUILD" --prefix "$tmp/first" >/dev/null
mv "$tmp/first" "$tmp/prefix"
P=$tmp/prefix
for f in bin/ssv lib/libssv_geometry.a lib/libssv_io.a lib/libssv_approx.a lib/libssv_sim.a \
         lib/libssv_scenes.a lib/cmake/SSVToolkit/SSVToolkitConfig.cmake \
         lib/cmake/SSVToolkit/SSVToolkitConfigVersion.cmake lib/cmake/SSVToolkit/FindSSVBullet.cmake \
         lib/cmake/SSVToolkit/SSVToolkitTargets.cmake lib/pkgconfig/ssv-sim.pc \
         include/ssv/geometry/version.h include/ssv/sim/bullet/ssv_collision_algorithm.h \
         include/ssv/io/ssv_json.h include/ssv/approx/approximate.h share/doc/ssv-toolkit/LICENSE; do
  [ -e "$P/$f" ] || fail "not installed: $f"
done
if [ "$BULLET" = source ]; then
  for f in lib/ssv/bullet/libBulletDynamics-float64.a lib/ssv/bullet/libBulletCollision-float64.a \
           lib/ssv/bullet/libLinearMath-float64.a lib/ssv/bullet/libHACD-float64.a \
           include/ssv/bullet/btBulletDynamicsCommon.h include/ssv/bullet/HACD/hacdHACD.h \
           lib/pkgconfig/ssv-bullet.pc share/doc/ssv-toolkit/bullet-LICENSE.txt; do
    [ -e "$P/$f" ] || fail "not installed: $f"
  done
fi
for needle in "$BUILD" "$tmp/first"; do
  hits=$(grep -rlaF "$needle" "$P" || true)
  [ -z "$hits" ] || fail "installed files name $needle: $hits"
done
while IFS= read -r f; do
  if grep -Iq . "$f"; then fail "text file names the source tree: $f"; fi
  other=$(strings -a "$f" | grep -F "$SRC" | grep -vxF "$SRC" || true)
  [ -z "$other" ] || fail "$f names paths in the source tree: $other"
done < <(grep -rlaF "$SRC" "$P" || true)
step "installed $(find "$P" -type f | wc -l) files, no build paths"

# 2. the moved command.
"$P/bin/ssv" --version | tee "$tmp/version.txt"
grep -qx "ssv [0-9]*\.[0-9]*\.[0-9]*" "$tmp/version.txt" || fail "no toolkit version line"
grep -qx "\.ssv\.json format [0-9]*" "$tmp/version.txt" || fail "no format version line"
if [ "$BULLET" = source ]; then
  grep -qx "Bullet [0-9.]* source thread-safe double" "$tmp/version.txt" || fail "no Bullet build line"
else
  grep -qx "Bullet [0-9.]* system double" "$tmp/version.txt" || fail "no Bullet build line"
fi

# 3. pkg-config, from the moved prefix.
pkgc() { PKG_CONFIG_PATH="$P/lib/pkgconfig" pkg-config "$@"; }
for m in geometry io approx sim scenes; do
  [ "$(realpath "$(pkgc --variable=includedir ssv-$m)")" = "$P/include" ] || fail "ssv-$m.pc: includedir"
  [ "$(realpath "$(pkgc --variable=libdir ssv-$m)")" = "$P/lib" ] || fail "ssv-$m.pc: libdir"
done
pc=$(pkgc --cflags --libs ssv-scenes)
for w in -lssv_scenes -lssv_approx -lssv_sim -lssv_io -lssv_geometry -DBT_USE_DOUBLE_PRECISION \
         -lBulletDynamics-float64 -lHACD-float64 -ltbb -ltinygltf -lassimp; do
  [[ " $pc " == *" $w "* ]] || fail "pkg-config ssv-scenes lacks $w: $pc"
done
if [ "$BULLET" = source ]; then
  [ "$(realpath "$(pkgc --variable=includedir ssv-bullet)")" = "$P/include/ssv/bullet" ] || fail "ssv-bullet.pc: includedir"
  [ "$(realpath "$(pkgc --variable=libdir ssv-bullet)")" = "$P/lib/ssv/bullet" ] || fail "ssv-bullet.pc: libdir"
  for w in "-I$(pkgc --variable=includedir ssv-bullet)" "-L$(pkgc --variable=libdir ssv-bullet)" -DBT_THREADSAFE=1; do
    [[ " $pc " == *" $w "* ]] || fail "pkg-config ssv-scenes lacks $w: $pc"
  done
fi
step "pkg-config resolves in the moved prefix"

# 4. the example, out of tree, against the moved prefix only.
cmake -S examples/bullet_world -B "$tmp/example" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$P" >"$tmp/example.log" || { cat "$tmp/example.log"; fail "example configure"; }
cmake --build "$tmp/example" -j"$JOBS" >>"$tmp/example.log" || { cat "$tmp/example.log"; fail "example build"; }
step "example built out of tree"
"$tmp/example/bullet_world" data/meshes/bunny00.off | tee "$tmp/example.txt" || fail "example: bodies not at rest"
[ "$(grep -c 'rest height' "$tmp/example.txt")" = 2 ] || fail "example printed no rest heights"
step "example ran"

# 5. the Debian package.
(cd "$BUILD" && cpack -G DEB -B "$tmp/deb" >"$tmp/cpack.log") || { cat "$tmp/cpack.log"; fail "cpack"; }
deb=$(ls "$tmp"/deb/ssv-toolkit_*.deb)
field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = ssv-toolkit ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$(sed -n 's/^ssv //p' "$tmp/version.txt")" ] || fail "Version: $(field Version)"
depends=$(field Depends)
has_dep() { [[ ", $depends," == *", $1 "* || ", $depends," == *", $1,"* ]]; }
for d in libeigen3-dev nlohmann-json3-dev libtinygltf-dev libassimp-dev zlib1g-dev \
         libnanoflann-dev libtbb-dev pkg-config libtbb12 libc6 libstdc++6; do
  has_dep "$d" || fail "Depends lacks $d: $depends"
done
for d in libbullet-dev libbullet-extras-dev libbullet3.24 libbullet-extras3.24; do
  if [ "$BULLET" = system ]; then
    has_dep "$d" || fail "Depends lacks $d: $depends"
  else  # the static Bullet ships inside the package
    has_dep "$d" && fail "Depends names $d with the source Bullet: $depends"
  fi
done
dpkg-deb -c "$deb" | awk '{print $6}' >"$tmp/files.txt"
for f in ./usr/bin/ssv ./usr/lib/libssv_sim.a ./usr/lib/cmake/SSVToolkit/SSVToolkitConfig.cmake \
         ./usr/lib/pkgconfig/ssv-sim.pc ./usr/include/ssv/geometry/version.h \
         ./usr/share/doc/ssv-toolkit/LICENSE ./usr/share/doc/ssv-toolkit/THIRD-PARTY.md; do
  grep -qxF "$f" "$tmp/files.txt" || fail "the .deb lacks $f"
done
if [ "$BULLET" = source ]; then
  for f in ./usr/lib/ssv/bullet/libBulletDynamics-float64.a ./usr/include/ssv/bullet/btBulletDynamicsCommon.h \
           ./usr/lib/pkgconfig/ssv-bullet.pc; do
    grep -qxF "$f" "$tmp/files.txt" || fail "the .deb lacks $f"
  done
fi
grep -v '^\./usr/' "$tmp/files.txt" | grep -vx '\./' && fail "the .deb installs outside /usr"
echo "package_check: $(basename "$deb"), $(du -k "$deb" | cut -f1) KiB, $(grep -vc '/$' "$tmp/files.txt") files; Depends: $depends"
step ".deb built and checked"
if [ "${SSV_DEB_CHROOT:-0}" = 1 ]; then
  bash tests/install/deb_chroot.sh "$deb"
  step "clean Debian 12 root"
fi
echo "package_check: ok"
