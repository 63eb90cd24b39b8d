#!/usr/bin/python3
"""Draws the loop logs of one `magsim run` output directory as a single PNG, `run.png` beside them.

Usage: scripts/plot_run.py results/runs/<config-name> [--output FILE.png]
Panels, one line per loop: roll and yaw against the commanded angles (paper Fig. 15), cumulative
roll and yaw effort (Fig. 16), cumulative dipole effort, and the wheel momentum. Needs Debian's
python3-matplotlib (Agg backend, no display). The run must have logged (output.log_interval_s > 0);
with a row per step (log_interval_s = step_s) the effort curves end exactly on summary.json's values.
Exit status 2, with a message naming the file, when the directory holds no usable run.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def fail(message):
    print("plot_run.py: error: " + message, file=sys.stderr)
    sys.exit(2)


def read_log(path):
    """The columns of a loop log as lists of floats, keyed by the header's names (with units)."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if len(rows) < 2:
        fail(f"{path}: no data rows")
    header = rows[0]
    columns = {name: [] for name in header}
    for line_number, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            fail(f"{path}:{line_number}: {len(row)} columns, the header has {len(header)}")
        try:
            for name, cell in zip(header, row):
                columns[name].append(float(cell))
        except ValueError:
            fail(f"{path}:{line_number}: not a number in the row")
    return columns


def cumulative(values, interval_s):
    """Running sum of |value|·interval (the first sample starts the integral at zero)."""
    total, out = 0.0, []
    for v in values:
        out.append(total)
        total += abs(v) * interval_s
    return out


def main(argv):
    if len(argv) not in (1, 3) or (len(argv) == 3 and argv[1] != "--output"):
        fail("usage: plot_run.py RUN_DIR [--output FILE.png]")
    directory = argv[0]
    output = argv[2] if len(argv) == 3 else os.path.join(directory, "run.png")

    summary_path = os.path.join(directory, "summary.json")
    try:
        with open(summary_path) as f:
            summary = json.load(f)
    except OSError as e:
        fail(f"{summary_path}: {e.strerror} (is this a magsim run directory?)")
    except json.JSONDecodeError as e:
        fail(f"{summary_path}:{e.lineno}: not valid JSON ({e.msg})")
    scenario = summary["scenario"]     # the configuration as read (the YAML's keys and units)
    resolved = summary["resolved"]     # what it resolved to (epoch, orbit, model files)
    interval_s = scenario["output"]["log_interval_s"]
    if not interval_s:
        fail(f"{summary_path}: the run wrote no loop logs (output.log_interval_s = 0)")

    fig, axes = plt.subplots(2, 3, figsize=(15, 7.5), sharex=True)
    # Effort panels are cumulative, ∫|T| dt and ∫(|m_x| + |m_z|) dt, as the paper's Fig. 16: the
    # step command's derivative kick at t = 0 shows as a jump, the slow tail as a slope. They are
    # summed from the logged samples. Torques and dipoles are held over each step, so with a row per
    # step the sum is the integral of summary.json (to the logs' 9 digits); with coarser logs it
    # misses the fast kick and is only indicative, which the panels then say.
    exact = abs(interval_s - scenario["step_s"]) <= 1e-9 * scenario["step_s"]
    for loop in summary["loops"]:
        log = read_log(os.path.join(directory, loop["name"] + ".csv"))
        t = log["time_s"]
        label = f'{loop["name"]}: {loop["model"]}'
        axes[0][0].plot(t, log["roll_deg"], label=label, linewidth=1.0)
        axes[1][0].plot(t, log["yaw_deg"], label=label, linewidth=1.0)
        effort = loop["effort_applied_Nms"]
        axes[0][1].plot(t, cumulative(log["T_x_Nm"], interval_s), linewidth=1.0, label=f'{loop["name"]}: {effort[0]:.4g}')
        axes[1][1].plot(t, cumulative(log["T_z_Nm"], interval_s), linewidth=1.0, label=f'{loop["name"]}: {effort[2]:.4g}')
        dipole = [abs(x) + abs(z) for x, z in zip(log["m_x_Am2"], log["m_z_Am2"])]
        axes[0][2].plot(t, cumulative(dipole, interval_s), linewidth=1.0,
                        label=f'{loop["name"]}: {loop["dipole_effort_Am2s"]:.4g}')
        axes[1][2].plot(t, log["h_wheel_Nms"], label=label, linewidth=1.0)
    panels = [(axes[0][0], "roll [deg]"), (axes[1][0], "yaw [deg]"),
              (axes[0][1], "roll effort ∫|T_x| dt [N·m·s]"), (axes[1][1], "yaw effort ∫|T_z| dt [N·m·s]"),
              (axes[0][2], "dipole effort ∫(|m_x|+|m_z|) dt [A·m²·s]"), (axes[1][2], "wheel momentum h [N·m·s]")]
    for command in scenario["commands"]:
        roll_deg, yaw_deg = command["roll_deg"], command["yaw_deg"]
        axes[0][0].axhline(roll_deg, color="grey", linestyle=":", linewidth=1.0)
        axes[1][0].axhline(yaw_deg, color="grey", linestyle=":", linewidth=1.0)
    for ax, ylabel in panels:
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    for ax in (axes[0][1], axes[1][1], axes[0][2]):
        ax.legend(fontsize=8, title="summary.json", title_fontsize=8)
        if not exact:
            ax.set_title(f'approximate: a log row every {interval_s:g} s, steps of {scenario["step_s"]:g} s\n'
                         f'(--set output.log_interval_s={scenario["step_s"]:g} gives the exact curve)', fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    axes[0][0].legend(fontsize=8)
    orbit = resolved["orbit"]
    where = (f'{orbit["altitude_km"]:g} km, ' if "altitude_km" in orbit else "") + f'i = {orbit["inclination_deg"]:.2f}°'
    fig.suptitle(f'magsim run {os.path.basename(os.path.normpath(directory))}: {resolved["epoch_utc"]}, {where}, '
                 f'truth {resolved["truth_model"]}')
    fig.tight_layout()
    # Written beside the target and renamed: a failed draw never leaves half a PNG.
    temporary = output + ".tmp.png"
    try:
        fig.savefig(temporary, dpi=100)
        os.replace(temporary, output)
    except OSError as e:
        if os.path.exists(temporary):
            os.remove(temporary)
        fail(f"{output}: {e.strerror}")
    print("wrote", output)


if __name__ == "__main__":
    main(sys.argv[1:])
