# %% [markdown]
# # The hard-sphere equation of state from enskog's Python module
#
# Runs elastic hard spheres (event-driven MD) at a few packing fractions, built from
# dicts, and compares the measured excess compressibility y = pV/(NkT) - 1 with
# Carnahan-Starling, Hansen-Goos and Enskog's y = 4 phi g0 with the Ma-Ahmadi closure,
# all from `enskog.theory`. Cells (`# %%`) run one by one in VS Code or Jupyter (jupytext);
# as a script:
#
#     PYTHONPATH=build/release/python /usr/bin/python3 examples/python/phi_sweep.py [--quick]
#
# The full sweep (N = 500, 1000 time units per point) takes about 3 s on 2 cores; --quick
# (or ENSKOG_EXAMPLE_QUICK=1, what the test suite uses) a fraction of a second with N = 108
# and short runs, too short to mean much.

# %%
import os
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import enskog
from enskog import theory

QUICK = "--quick" in sys.argv[1:] or os.environ.get("ENSKOG_EXAMPLE_QUICK") == "1"
print(f"enskog {enskog.__version__} ({enskog.git_version}){' quick' if QUICK else ''}")

# %% [markdown]
# The base config: every key not given keeps its default (see docs/config.md, Config keys).
# Each point of the sweep changes only system.phi.

# %%
base = {
    "system": {"model": "hard", "n_particles": 108 if QUICK else 500, "init": "fcc"},
    "contact": {"restitution": 1.0},
    "drive": {"kind": "none"},  # elastic: energy is conserved, T stays at 1
    "run": {"equilibration_time": 5.0 if QUICK else 20.0, "time": 10.0 if QUICK else 1000.0,
            "sample_interval": 0.5, "seed": 1},
    "measure": {"snapshot_final": False},
}
phis = [0.1, 0.3] if QUICK else [0.1, 0.2, 0.3, 0.4, 0.45]
configs = [enskog.Config.from_dict(base, overrides=[f"system.phi={phi}"]) for phi in phis]
print(configs[0])

# %% [markdown]
# Run the points. `enskog.run` releases the GIL, so a thread pool runs them side by side
# (each run is single-threaded). Every run writes its output directory; here they go to a
# temporary directory that is removed at the end.

# %%
work = tempfile.TemporaryDirectory(prefix="enskog-phi-sweep-")


def run_point(phi, config):
    return enskog.run(config, out_dir=os.path.join(work.name, f"phi={phi}"))


with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
    results = list(pool.map(run_point, phis, configs))

# %% [markdown]
# The summary holds block-averaged means with standard errors; theory is vectorised over
# the numpy array of phi.

# %%
phi = np.array(phis)
y = np.array([r.summary["y"]["mean"] for r in results])
y_err = np.array([r.summary["y"]["stderr"] for r in results])
y_cs = theory.y_carnahan_starling(phi)
y_hg = theory.y_hansen_goos(phi)
y_ma = theory.y_enskog(phi, "ma_ahmadi")

print(f"{'phi':>5} {'y':>9} {'+-':>7} {'CS':>8} {'HG':>8} {'4phi g0 MA':>10} {'(y-CS)/CS':>10}")
for k in range(len(phi)):
    print(f"{phi[k]:5.2f} {y[k]:9.4f} {y_err[k]:7.4f} {y_cs[k]:8.4f} {y_hg[k]:8.4f} {y_ma[k]:10.4f} "
          f"{(y[k] - y_cs[k]) / y_cs[k]:+10.2%}")

# %% [markdown]
# The time series of one run: numpy arrays by column. Samples up to equilibration_time
# are not part of the summary's means.

# %%
ts = results[-1].timeseries
measured = ts["t"] > base["run"]["equilibration_time"]
print(f"phi = {phis[-1]}: columns {list(ts)}, {len(ts['t'])} samples, {measured.sum()} measured; "
      f"mean T = {ts['T_mean'][measured].mean():.4f}, mean y = {ts['y'][measured].mean():.4f}")

# %% [markdown]
# A figure, if matplotlib is installed.

# %%
try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("(matplotlib not installed: no figure)")
else:
    grid = np.linspace(0.02, 0.5, 100)
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(grid, theory.y_carnahan_starling(grid), label="Carnahan-Starling")
    ax.plot(grid, theory.y_enskog(grid, "ma_ahmadi"), "--", label="4 phi g0 (Ma-Ahmadi)")
    ax.errorbar(phi, y, yerr=y_err, fmt="o", label="enskog, hard spheres")
    ax.set_xlabel("phi")
    ax.set_ylabel("y")
    ax.legend()
    fig.tight_layout()
    fig.savefig("phi_sweep.png", dpi=120)
    print("figure: phi_sweep.png")

# %%
work.cleanup()
