"""Closed-loop penalty of the paper maneuver against the on-board field model's degree.

One run flies a loop per on-board degree (IGRF12 truncated at degree n) beside the full model's loop;
summary.json's `penalties` block gives each loop's effort penalty against it [%]. Usage:
    python3 degree_sweep.py [--duration-s 12000] [--output degree_sweep.png]
"""
import argparse
import pathlib

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import magsim

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--duration-s", type=float, default=12000.0, help="maneuver duration [s]")
parser.add_argument("--output", default="degree_sweep.png", help="figure file")
args = parser.parse_args()

config = pathlib.Path(__file__).resolve().parents[2] / "configs" / "paper_maneuver.yaml"
degrees = list(range(1, 13))
loops = [f"{{name: deg{n}, actuation: allocation, model: {{model: IGRF12, kind: degree, degree: {n}}}}}" for n in degrees]
loops.append("{name: igrf, actuation: allocation, model: {model: IGRF12, kind: reference}}")
result = magsim.run(config, set=[f"duration_s={args.duration_s}", "output.log_interval_s=0",
                                 "loops=[" + ", ".join(loops) + "]"])
penalty = {p["name"]: p["dipole_effort"] for p in result.summary["penalties"]["loops"]}
values = [penalty[f"deg{n}"] for n in degrees]

fig, ax = plt.subplots(figsize=(6, 4))
ax.semilogy(degrees, [abs(v) for v in values], "o-")
ax.set(xlabel="on-board IGRF12 degree", ylabel="|dipole effort penalty| vs degree 13 [%]",
       title=f"Paper maneuver, {args.duration_s:g} s")
ax.grid(True, which="both", alpha=0.3)
fig.savefig(args.output, dpi=120, bbox_inches="tight")
for n, v in zip(degrees, values):
    print(f"degree {n:2d}: dipole effort penalty {v:+.4g} %")
print(f"wrote {args.output}")
