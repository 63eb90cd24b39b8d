"""`cmake --install` puts the package under <prefix>/lib/python3/dist-packages; a moved prefix
imports and runs outside the repository and uses its own data. Truth: the documented layout
(docs/python.md) and the build tree's results for the same inputs."""
import json
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np

import magsim

SCRIPT = r"""
import json, sys
import numpy as np
import magsim
print(json.dumps({
    "package": magsim.__file__,
    "path": magsim.data_search_path(),
    "field": magsim.field("IGRF14", [2026.5, 2026.5], [45.0, -60.0], [-75.0, 120.0], [500.0, 0.0]).tolist(),
    "summary": magsim.run(sys.argv[1], set=["duration_s=600"]).summary,
}))
"""


def test_moved_prefix_imports_and_runs(tmp_path):
    build = pathlib.Path(os.environ.get("MAGSIM_BUILD_DIR", pathlib.Path(__file__).resolve().parents[2] / "build"))
    subprocess.run(["cmake", "--install", str(build), "--prefix", str(tmp_path / "prefix")], check=True,
                   capture_output=True)
    moved = tmp_path / "moved"
    shutil.move(tmp_path / "prefix", moved)
    work = tmp_path / "work"
    work.mkdir()
    shutil.copy(moved / "share" / "magsim" / "configs" / "paper_maneuver.yaml", work)
    env = {k: v for k, v in os.environ.items() if k not in ("MAGSIM_DATA_DIR", "PYTHONPATH")}
    env["PYTHONPATH"] = str(moved / "lib" / "python3" / "dist-packages")
    p = subprocess.run([sys.executable, "-c", SCRIPT, "paper_maneuver.yaml"], cwd=work, env=env,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    got = json.loads(p.stdout)
    assert got["package"].startswith(str(moved))
    data = str(moved / "share" / "magsim" / "data")
    assert data in got["path"]
    assert got["summary"]["resolved"]["truth_model_file"] == os.path.join(data, "igrf", "IGRF12.SHC")
    # The same numbers as the build tree's module from the repository's copy of the same files.
    here = magsim.field("IGRF14", [2026.5, 2026.5], [45.0, -60.0], [-75.0, 120.0], [500.0, 0.0])
    assert np.array_equal(np.array(got["field"]), here)
