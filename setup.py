"""The build of the Python package dtec for pip (pyproject.toml; docs/python.md).

`python3 -m pip install --no-build-isolation .` lands here: CMake configures
the project into a build directory of its own and builds the target
dtec_python only (the compiled module, the libraries it links, the
pure-Python files and the packaged configs/paper.toml), for the interpreter
that runs pip. Everything that target puts into <build>/python/dtec/ is the
package: it is copied whole into the wheel, so a file generated there by
the CMake build is installed too.

Environment:
  DTEC_BUILD_DIR             the CMake build directory (default build/pip;
                             kept, so a second install rebuilds what changed)
  DTEC_CMAKE_ARGS            more arguments for the configure step
                             (e.g. "-DDTEC_ARCH=auto")
  CMAKE_BUILD_PARALLEL_LEVEL parallel jobs (default: every CPU)
ccache is used when it is on PATH.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
BUILD = Path(os.environ.get("DTEC_BUILD_DIR") or ROOT / "build" / "pip").resolve()
BUILD.mkdir(parents=True, exist_ok=True)


def cmake_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    m = re.search(r"project\(\s*dtec\s+VERSION\s+([0-9.]+)", text)
    if not m:
        raise RuntimeError("CMakeLists.txt: no project(dtec VERSION ...)")
    return m.group(1)


class CMakeBuildPy(build_py):
    """build_py that builds the package with CMake instead of copying python/dtec/."""

    def run(self):
        configure = ["cmake", "-S", str(ROOT), "-B", str(BUILD), "-DCMAKE_BUILD_TYPE=Release",
                     f"-DPython_EXECUTABLE={sys.executable}"]
        if shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        configure += shlex.split(os.environ.get("DTEC_CMAKE_ARGS", ""))
        subprocess.check_call(configure)
        build = ["cmake", "--build", str(BUILD), "--target", "dtec_python"]
        if not os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL"):
            build += ["-j", str(os.cpu_count() or 1)]
        subprocess.check_call(build)
        src = BUILD / "python" / "dtec"
        dst = Path(self.build_lib) / "dtec"
        if dst.exists():
            shutil.rmtree(dst)
        shutil.copytree(src, dst, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))


class BinaryDistribution(Distribution):
    """A wheel for this platform and interpreter (the package holds _dtec*.so)."""

    def has_ext_modules(self):
        return True


setup(
    version=cmake_version(),
    packages=["dtec"],
    package_dir={"dtec": "python/dtec"},
    cmdclass={"build_py": CMakeBuildPy},
    distclass=BinaryDistribution,
    # setuptools' own files beside the CMake build, not in the repository's
    # build/ (the default CMake build directory).
    options={"build": {"build_base": str(BUILD / "setuptools")},
             "egg_info": {"egg_base": str(BUILD)}},
    zip_safe=False,
)
