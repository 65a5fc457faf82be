"""Builds the ssv extension with the project's CMake (no download): `pip install
--no-build-isolation .`. SSV_BUILD_DIR (default build-python) is the CMake build folder, reused
between installs (an existing build, e.g. SSV_BUILD_DIR=build, keeps its settings); CMAKE_ARGS
are passed to the configure step. The module is built for Debian's python3 (/usr/bin/python3)
unless the folder is new, where the installing interpreter is used."""

import os
import pathlib
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("SSV_BUILD_DIR", ROOT / "build-python")).resolve()
        configure = ["cmake", "-S", str(ROOT), "-B", str(build)]
        if not (build / "CMakeCache.txt").exists():  # a new folder: the module's needs only
            configure += ["-DCMAKE_BUILD_TYPE=Release", f"-DPython_EXECUTABLE={sys.executable}",
                          "-DSSV_BUILD_TESTS=OFF", "-DSSV_BUILD_BENCHMARKS=OFF",
                          "-DSSV_BUILD_VIEWER=OFF"]
        configure += shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", str(build), "--target", "ssv_python",
                               "-j", str(os.cpu_count() or 1)])
        built = next((build / "python" / "ssv").glob("_ssv*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(ext_modules=[Extension("ssv._ssv", sources=[])], cmdclass={"build_ext": CMakeBuild})
