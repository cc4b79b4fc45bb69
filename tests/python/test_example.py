"""examples/python/phi_sweep.py runs (quick settings) and prints its table, so that the
example cannot rot."""
import os
import re
import subprocess
import sys

import enskog


def test_phi_sweep_example_runs(source_dir, tmp_path):
    script = source_dir / "examples" / "python" / "phi_sweep.py"
    # the module under test, wherever PYTHONPATH (maybe relative) found it
    env = {**os.environ, "ENSKOG_EXAMPLE_QUICK": "1", "PYTHONPATH": os.path.dirname(enskog.__file__)}
    done = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    # one table row per point: phi, y, +-, CS, HG, MA, deviation
    rows = [line.split() for line in done.stdout.splitlines() if re.match(r"\s*0\.\d\d\s+-?\d", line)]
    assert [r[0] for r in rows] == ["0.10", "0.30"]
    for r in rows:
        y, cs = float(r[1]), float(r[3])
        assert abs(y - cs) < 0.2 * cs  # quick runs, N = 108: only roughly Carnahan-Starling
    assert "columns ['t', 'T', 'T_mean', 'y', 'collisions']" in done.stdout
