"""`cmake --install` puts a working package into the interpreter's
dist-packages under the prefix: imported from there alone (not the build
tree), it meshes as the build tree's module does."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

import isomesh

BUILD = Path(os.environ.get("ISOMESH_BUILD_DIR", Path(__file__).resolve().parents[2] / "build"))

PROBE = """
import isomesh, numpy as np
z, y, x = np.mgrid[:24, :25, :26]
v = (((z - 11.2) ** 2 + (y - 12.1) ** 2 + (x - 12.7) ** 2) ** 0.5).astype(np.float32)
print(isomesh.__file__, isomesh.__version__)
print(len(isomesh.marching_cubes(v, 8.0, gradient_direction='ascent')[1]))
"""


def test_installed_package_imports_and_meshes(tmp_path):
    prefix = tmp_path / "prefix"
    r = subprocess.run(["cmake", "--install", str(BUILD), "--component", "python", "--prefix", str(prefix)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    site = prefix / "lib" / version / "dist-packages"
    assert (site / "isomesh" / "__init__.py").exists()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    r = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    where, version, count = r.stdout.split()
    assert version == isomesh.__version__ and version.count(".") == 2
    assert Path(where).resolve().is_relative_to(site.resolve())
    z, y, x = np.mgrid[:24, :25, :26]
    v = (((z - 11.2) ** 2 + (y - 12.1) ** 2 + (x - 12.7) ** 2) ** 0.5).astype(np.float32)
    assert int(count) == len(isomesh.marching_cubes(v, 8.0, gradient_direction="ascent")[1]) > 0
