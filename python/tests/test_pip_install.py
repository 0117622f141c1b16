"""`pip install --no-build-isolation --no-index` of the repository into a
fresh venv of Debian's /usr/bin/python3, then dtec from a directory outside
the repository: the default configuration (the packaged paper.toml), a reset
and a step, and a file that the build left in the package directory
(standing for generated stubs) installed with it.

The ctest entry python-pip-install (not part of python-pytest). It keeps the
CMake build directory of the install in build/pip-test/
(DTEC_PIP_TEST_BUILD_DIR; a temporary one without it), so that a rerun
rebuilds nothing. Measured on 2 shared cores (AMD EPYC), the venv taking
3 s: pip 4 s with the build directory kept, 11 s for a fresh build
directory with the objects in ccache, 150 s with ccache off
(CCACHE_DISABLE=1: a clean clone's first build of the module and the
libraries it links); ctest gives it 30 min.
"""
import os
import pathlib
import subprocess
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SYSTEM_PYTHON = "/usr/bin/python3"  # Debian's, with python3-numpy, -pip, -setuptools, -wheel

CHECK = """
import os, sys
import numpy as np
import dtec
from dtec import _test_generated
here = os.path.realpath(os.path.dirname(dtec.__file__))
assert here.startswith(os.path.realpath(sys.prefix) + os.sep), here
assert dtec.DEFAULT_CONFIG == os.path.join(here, "configs", "paper.toml"), dtec.DEFAULT_CONFIG
assert not os.path.exists("configs")
e = dtec.Env()
obs, info = e.reset(seed=1)
assert obs.shape == (e.state_dim,) and info["seed"] == 1
obs, reward, terminated, truncated, info = e.step(np.zeros(e.action_dim, np.float32))
assert np.isfinite(reward) and info["slot"] == 0
print("ok", here, _test_generated.VALUE)
"""


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    assert p.returncode == 0, f"{cmd}\n{p.stdout}\n{p.stderr}"
    return p.stdout


@pytest.mark.skipif(not os.path.exists(SYSTEM_PYTHON), reason="needs Debian's /usr/bin/python3")
def test_pip_install_into_a_venv_and_import_from_elsewhere(tmp_path):
    build = pathlib.Path(os.environ.get("DTEC_PIP_TEST_BUILD_DIR") or tmp_path / "build")
    # A file the CMake build leaves in the package directory is installed.
    (build / "python" / "dtec").mkdir(parents=True, exist_ok=True)
    (build / "python" / "dtec" / "_test_generated.py").write_text("VALUE = 'generated'\n")

    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env.update(DTEC_BUILD_DIR=str(build), PIP_CONFIG_FILE=os.devnull,
               PIP_DISABLE_PIP_VERSION_CHECK="1", OMP_NUM_THREADS="1")
    env.setdefault("CMAKE_BUILD_PARALLEL_LEVEL", "2")
    venv = tmp_path / "venv"
    t0 = time.monotonic()
    run([SYSTEM_PYTHON, "-m", "venv", "--system-site-packages", str(venv)], env=env)
    t1 = time.monotonic()
    python = str(venv / "bin" / "python")
    run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-cache-dir",
         str(ROOT)], env=env, cwd=tmp_path)
    t2 = time.monotonic()
    print(f"venv {t1 - t0:.1f} s, pip install {t2 - t1:.1f} s")

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    out = run([python, "-c", CHECK], env=env, cwd=elsewhere)
    assert out.startswith("ok ") and out.strip().endswith(" generated"), out
    assert not (ROOT / "dtec.egg-info").exists()  # setuptools' files stay in the build directory
