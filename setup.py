"""`pip install .`: builds the polarscan module with CMake for the interpreter pip runs under and installs it.

Offline, with Debian's setuptools, wheel, CMake and NumPy (docs/python.md):

    python3 -m venv --system-site-packages venv
    venv/bin/pip install --no-build-isolation --no-index .

CMake builds only the module's target, polarscan_python, in the first of these build trees:

- POLARSCAN_BUILD_DIR, when set (configured here when it holds no CMake cache yet);
- the source tree's build/ (scripts/build.sh's), when it builds the module for this same interpreter;
- build/pip-<hash of the interpreter>, configured here in Release for this interpreter
  (-DPython3_EXECUTABLE=...), without tests and benchmarks.

CMAKE_ARGS adds configure options (e.g. "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"), CMAKE_BUILD_PARALLEL_LEVEL
sets the build's jobs (default: the machine's cores).
"""
import hashlib
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
TARGET = "polarscan_python"


def cmake_version():
    """The CMake project's version: one number for the library, the CLI and the Python package."""
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(polarscan VERSION ([0-9.]+)", text).group(1)


def interpreter():
    """The real file of this interpreter (a venv's python is a link to its base interpreter)."""
    return os.path.realpath(getattr(sys, "_base_executable", sys.executable))


def cache_entry(build_dir, name):
    """The value of `name` in build_dir's CMakeCache.txt, or None."""
    cache = pathlib.Path(build_dir) / "CMakeCache.txt"
    if not cache.is_file():
        return None
    match = re.search(rf"^{name}:[A-Z]+=(.*)$", cache.read_text(), re.MULTILINE)
    return match.group(1) if match else None


def builds_module_for_this_interpreter(build_dir):
    python = cache_entry(build_dir, "Python3_EXECUTABLE")
    return (cache_entry(build_dir, "POLARSCAN_BUILD_PYTHON") == "ON" and python is not None
            and os.path.realpath(python) == interpreter())


def require_numpy():
    try:
        import numpy  # noqa: F401  (the module needs it at import)
    except ImportError as error:
        sys.exit(f"polarscan needs NumPy for {sys.executable}: import numpy failed ({error}). Install it for this "
                 "interpreter, or make a venv of one that has it: python3 -m venv --system-site-packages venv "
                 "(Debian: apt-get install python3-numpy)")


def configure(build_dir):
    require_numpy()
    command = ["cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
               f"-DPython3_EXECUTABLE={sys.executable}", "-DPOLARSCAN_BUILD_TESTS=OFF",
               "-DPOLARSCAN_BUILD_BENCHMARKS=OFF", *shlex.split(os.environ.get("CMAKE_ARGS", ""))]
    subprocess.run(command, check=True)
    if cache_entry(build_dir, "POLARSCAN_BUILD_PYTHON") != "ON":
        sys.exit(f"CMake turned the Python bindings off for {sys.executable} in {build_dir}: pybind11 "
                 "(pybind11-dev), NumPy or the Python headers (python3-dev) are missing; its output above says which")


def build_tree():
    """The CMake build tree to build the module in, configured."""
    given = os.environ.get("POLARSCAN_BUILD_DIR")
    if given:
        build_dir = pathlib.Path(given).resolve()
        if cache_entry(build_dir, "CMAKE_HOME_DIRECTORY") is None:
            configure(build_dir)
        elif not builds_module_for_this_interpreter(build_dir):
            sys.exit(f"POLARSCAN_BUILD_DIR={build_dir} does not build the Python module for {interpreter()} "
                     f"(POLARSCAN_BUILD_PYTHON={cache_entry(build_dir, 'POLARSCAN_BUILD_PYTHON')}, Python3_EXECUTABLE="
                     f"{cache_entry(build_dir, 'Python3_EXECUTABLE')}): unset it, or configure that tree with "
                     f"-DPython3_EXECUTABLE={sys.executable}")
        return build_dir
    if builds_module_for_this_interpreter(ROOT / "build"):
        return ROOT / "build"
    build_dir = ROOT / "build" / ("pip-" + hashlib.sha1(interpreter().encode()).hexdigest()[:10])
    if not builds_module_for_this_interpreter(build_dir):
        configure(build_dir)
    return build_dir


class CMakeBuild(build_ext):
    """Builds the extension with CMake (target polarscan_python) and copies it to where setuptools packs it."""

    def build_extension(self, ext):
        build_dir = build_tree()
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build_dir), "--target", TARGET, "-j", jobs], check=True)
        built = build_dir / "python" / ("polarscan" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.is_file():
            sys.exit(f"CMake built {TARGET} but {built} is missing")
        destination = pathlib.Path(self.get_ext_fullpath(ext.name))
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, destination)


SETUPTOOLS_DIR = ROOT / "build" / "setuptools"  # setuptools' own build and metadata, out of the source tree
SETUPTOOLS_DIR.mkdir(parents=True, exist_ok=True)
setup(
    version=cmake_version(),
    packages=[],
    ext_modules=[Extension("polarscan", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(SETUPTOOLS_DIR)}, "egg_info": {"egg_base": str(SETUPTOOLS_DIR)}},
)
