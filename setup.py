"""pip install --no-build-isolation . : builds the rbso Python package with CMake (README "Python").

Offline, with Debian's pip, setuptools and wheel (scripts/install-deps.sh installs them and every
library the build needs). Debian's python3 refuses pip installs into the system
(PEP 668): use a virtual environment that sees Debian's numpy and pandas:
    python3 -m venv --system-site-packages .venv && .venv/bin/pip install --no-build-isolation .
RBSO_PREBUILT_MODULE=<path to _rbso*.so> skips the build and packages that module (the tests do).
"""

import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        for line in f:
            if line.startswith("project(rbso VERSION"):
                return line.split()[2]
    raise RuntimeError("no version in CMakeLists.txt")


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        module = os.environ.get("RBSO_PREBUILT_MODULE")
        if not module:
            build = os.path.join(ROOT, "build-python")
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                                   "-DRBSO_BUILD_TESTS=OFF", "-DRBSO_BUILD_BENCH=OFF", "-DRBSO_BUILD_PYTHON=ON",
                                   f"-DPython3_EXECUTABLE={sys.executable}"])
            subprocess.check_call(["cmake", "--build", build, "--target", "_rbso", f"-j{os.cpu_count() or 2}"])
            found = glob.glob(os.path.join(build, "python", "rbso", "_rbso*.so"))
            if len(found) != 1:
                raise RuntimeError(f"expected one built module in {build}/python/rbso, found {found}")
            module = found[0]
        dest = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        shutil.copyfile(module, dest)


setup(
    name="rbso",
    version=version(),
    description="Robotic Brain Storm Optimization with pluggable motion planners",
    license="BSD-3-Clause",
    packages=["rbso"],
    package_dir={"rbso": "python/rbso"},
    ext_modules=[CMakeExtension("rbso._rbso")],
    cmdclass={"build_ext": CMakeBuild},
    python_requires=">=3.9",
    zip_safe=False,
)
