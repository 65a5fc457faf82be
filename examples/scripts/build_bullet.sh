#!/usr/bin/env bash
# Builds Bullet 3.24 from Debian's source package, thread-safe, into a prefix the toolkit links
# with -DSSV_BULLET=source (the default). Cached by version, outside the clone: a second run
# with the same version and recipe returns at once; concurrent runs wait for each other (flock).
#   usage: build_bullet.sh [CACHE_DIR]   (default: ${XDG_CACHE_HOME:-$HOME/.cache}/ssv/bullet)
# Prints the prefix (CACHE_DIR/<version>/prefix: lib/, include/bullet/, share/doc/bullet/) on
# stdout; everything else goes to stderr.
#
# Fetches the source with `apt-get source` through a private source list kept in CACHE_DIR
# (the machine's apt configuration stays untouched; needs dpkg-dev and Debian's archive
# keyring, debian-archive-keyring), unpacks it with dpkg-source -x (Debian's patches give the
# libraries their -float64 suffix) and builds with BULLET2_MULTITHREADING=ON (BT_THREADSAFE:
# btDiscreteDynamicsWorldMt, btSequentialImpulseConstraintSolverMt, btConstraintSolverPoolMt,
# the task schedulers) in double precision, static with position-independent code, only the
# libraries the toolkit links: LinearMath, BulletCollision, BulletDynamics, HACD (the hull
# baseline) and the Serialize importers (BulletFileLoader, BulletWorldImporter: the .bullet
# export test). Built with g++ (the C++ ABI clang's builds link as well).
# SSV_BULLET_SUITE (default bookworm) and SSV_BULLET_SOURCE_VERSION (default 3.24+dfsg-2) pick
# the package; SSV_BULLET_JOBS the build's parallelism (default: all cores).
set -euo pipefail
CACHE_ARG=${1:-${XDG_CACHE_HOME:-$HOME/.cache}/ssv/bullet}
CACHE=$(mkdir -p "$CACHE_ARG" && cd "$CACHE_ARG" && pwd)
SUITE=${SSV_BULLET_SUITE:-bookworm}
VERSION=${SSV_BULLET_SOURCE_VERSION:-3.24+dfsg-2}
JOBS=${SSV_BULLET_JOBS:-$(nproc)}
DIR="$CACHE/$VERSION"
PREFIX="$DIR/prefix"
STAMP="$PREFIX/.ssv-built"
LIBS=(LinearMath BulletCollision BulletDynamics HACD BulletFileLoader BulletWorldImporter)
# The recipe: a stamp with other contents (another suite, option set or library list) rebuilds.
RECIPE="bullet $VERSION ($SUITE): BULLET2_MULTITHREADING=ON USE_DOUBLE_PRECISION=ON static PIC ${LIBS[*]}"
if [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$RECIPE" ]; then
  echo "$PREFIX"
  exit 0
fi
exec 9>"$CACHE/$VERSION.lock"
flock 9
if [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$RECIPE" ]; then  # built while waiting
  echo "$PREFIX"
  exit 0
fi
log() { echo "build_bullet: $*" >&2; }
for tool in apt-get dpkg-source cmake g++; do
  command -v "$tool" >/dev/null || { log "needs $tool (apt-get install dpkg-dev cmake g++)"; exit 1; }
done
KEYRING=/usr/share/keyrings/debian-archive-keyring.gpg
[ -f "$KEYRING" ] || { log "needs $KEYRING (apt-get install debian-archive-keyring)"; exit 1; }
rm -rf "$DIR"
mkdir -p "$DIR/apt/lists/partial" "$DIR/apt/cache/archives/partial" "$DIR/src"
echo "deb-src [signed-by=$KEYRING] http://deb.debian.org/debian $SUITE main" \
  >"$DIR/apt/sources.list"
APT=(apt-get -q -o "Dir::Etc::SourceList=$DIR/apt/sources.list" -o "Dir::Etc::SourceParts=/dev/null"
  -o "Dir::State::Lists=$DIR/apt/lists" -o "Dir::Cache=$DIR/apt/cache"
  -o "APT::Sandbox::User=$(id -un)")
log "fetching bullet $VERSION ($SUITE) into $DIR/src"
"${APT[@]}" update >&2
(cd "$DIR/src" && "${APT[@]}" source --download-only "bullet=$VERSION" >&2)
(cd "$DIR/src" && dpkg-source -x "bullet_$VERSION.dsc" bullet >&2)
log "building into $PREFIX ($JOBS jobs)"
GENERATOR=()
if command -v ninja >/dev/null; then GENERATOR=(-G Ninja); fi
# Static libraries with position-independent code; the extras the toolkit does not link are off.
# Source paths in the objects are relative to the source tree (no cache path in what ships).
cmake -S "$DIR/src/bullet" -B "$DIR/build" "${GENERATOR[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_CXX_FLAGS="-ffile-prefix-map=$DIR/src/bullet/=" -DCMAKE_C_FLAGS="-ffile-prefix-map=$DIR/src/bullet/=" \
  -DCMAKE_INSTALL_PREFIX="$PREFIX" -DCMAKE_POSITION_INDEPENDENT_CODE=ON -DBUILD_SHARED_LIBS=OFF \
  -DINSTALL_LIBS=ON -DINSTALL_EXTRA_LIBS=ON \
  -DBULLET2_MULTITHREADING=ON -DUSE_DOUBLE_PRECISION=ON -DBUILD_BULLET3=OFF \
  -DBUILD_EXTRAS=ON -DBUILD_BULLET_ROBOTICS_GUI_EXTRA=OFF -DBUILD_BULLET_ROBOTICS_EXTRA=OFF \
  -DBUILD_OBJ2SDF_EXTRA=OFF -DBUILD_INVERSE_DYNAMIC_EXTRA=OFF -DBUILD_CONVEX_DECOMPOSITION_EXTRA=OFF \
  -DBUILD_GIMPACTUTILS_EXTRA=OFF -DBUILD_PYBULLET=OFF -DBUILD_BULLET2_DEMOS=OFF -DBUILD_CPU_DEMOS=OFF \
  -DBUILD_OPENGL3_DEMOS=OFF -DBUILD_UNIT_TESTS=OFF >&2
cmake --build "$DIR/build" -j"$JOBS" --target "${LIBS[@]/%/-float64}" >&2
# Install only what was built (Bullet's whole install target would build every library first):
# each folder's own install script, then the stamp (the recipe).
log "installing"
for d in src/LinearMath src/BulletCollision src/BulletDynamics Extras/HACD \
  Extras/Serialize/BulletFileLoader Extras/Serialize/BulletWorldImporter; do
  cmake -DCMAKE_INSTALL_LOCAL_ONLY=ON -P "$DIR/build/$d/cmake_install.cmake" >&2
done
# The top-level headers (btBulletCollisionCommon.h, btBulletDynamicsCommon.h) and the licences
# (Bullet's zlib LICENSE.txt; Debian's copyright file, which also covers HACD's BSD-3-Clause).
cp "$DIR/src/bullet/src/"*.h "$PREFIX/include/bullet/"
mkdir -p "$PREFIX/share/doc/bullet"
cp "$DIR/src/bullet/LICENSE.txt" "$DIR/src/bullet/debian/copyright" "$PREFIX/share/doc/bullet/"
for l in "${LIBS[@]}"; do
  [ -f "$PREFIX/lib/lib$l-float64.a" ] || { log "missing $PREFIX/lib/lib$l-float64.a"; exit 1; }
done
echo "$RECIPE" >"$STAMP"
rm -rf "$DIR/apt" "$DIR/build"  # the source stays (what the prefix was built from)
log "done"
echo "$PREFIX"
