# The Debian package (`cpack -G DEB` in the build folder): ssv-toolkit_<version>_<arch>.deb with
# everything SSVInstall.cmake installs under /usr. Depends: the shared libraries of the `ssv`
# command (computed by dpkg-shlibdeps, package dpkg-dev) plus the -dev packages a consumer of
# the CMake package or the pkg-config files needs: the libraries are static, so their
# dependencies' headers and link libraries come from those packages.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ssv-toolkit)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "SSV Toolkit")
set(CPACK_PACKAGE_CONTACT "SSV Toolkit maintainers <ssv-toolkit@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "swept sphere volume approximation and SSV collision for Bullet")
set(CPACK_PACKAGE_DESCRIPTION
    "Turns closed triangle meshes into swept sphere volumes (spheres, capsules, rounded\n rectangles) and collides them in Bullet (double precision) with an SSV narrow phase.\n Ships the ssv command, static libraries, headers, the CMake package SSVToolkit and\n pkg-config files.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What find_package(SSVToolkit) and the .pc files find: the Bullet build (FindSSVBullet.cmake:
# with SSV_BULLET=source the static Bullet inside the package; with system pkg-config
# bullet-float64 >= the version built against and HACD-float64) and the other libraries'
# development files (zlib1g-dev: libassimp-dev's CMake targets name libz.so without depending on it).
set(_ssv_deb_bullet "")
if(SSV_BULLET STREQUAL "system")
  set(_ssv_deb_bullet "libbullet-dev (>= ${SSV_BULLET_VERSION}), libbullet-extras-dev (>= ${SSV_BULLET_VERSION}), ")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "${_ssv_deb_bullet}libeigen3-dev (>= 3.4), nlohmann-json3-dev (>= 3.11), libtinygltf-dev, libassimp-dev, zlib1g-dev, libnanoflann-dev (>= 1.4), libtbb-dev, pkg-config")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "cmake (>= 3.25), g++")
include(CPack)
