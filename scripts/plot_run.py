#!/usr/bin/python3
"""Draws the loop logs of one `magsim run` output directory as a single PNG, `run.png` beside them.

Usage: scripts/plot_run.py results/runs/<config-name> [--output FILE.png]
Panels, one line per loop: roll, pitch and yaw against the commanded angles (paper Fig. 15, the
commands drawn as the step schedule they are), the cumulative applied effort per axis (Fig. 16),
the cumulative dipole effort, the wheel momentum and the body rate. A run with flight modes (the
logs' text `mode` column) gets a timeline of each loop's modes as shaded spans, and every time
panel is shaded with the modes of the first loop.

Effort: summary.json holds the exact integrals (summed at every integration step); the logs hold a
row every output.log_interval_s. With a row per step (log_interval_s = step_s) the cumulative sums
of the logged values are those integrals, and the curves end on summary.json's values. With
coarser logs the curves are sums of samples only: they are drawn dashed, the panel's title says
they are approximate, and summary.json's exact total is marked at the end of each curve.

Needs Debian's python3-matplotlib (Agg backend, no display). The run must have logged
(output.log_interval_s > 0). Exit status 2, with a message naming the file, when the directory
holds no usable run.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# A readable figure whatever the run: the size is fixed and capped, never derived from the data.
FIGURE_WIDTH_IN = 16.0
FIGURE_HEIGHT_IN = 10.5
DPI = 100
MODE_COLOURS = ["#4c72b0", "#dd8452", "#55a868", "#c44e52", "#8172b3", "#937860", "#da8bc3", "#8c8c8c"]


def fail(message):
    print("plot_run.py: error: " + message, file=sys.stderr)
    sys.exit(2)


def read_log(path):
    """The columns of a loop log keyed by the header's names (with units): lists of floats, except the
    text column `mode` (the flight mode's name), kept as strings. An empty cell reads as NaN."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if len(rows) < 2:
        fail(f"{path}: no data rows")
    header = rows[0]
    text = {"mode"}
    columns = {name: [] for name in header}
    for line_number, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            fail(f"{path}:{line_number}: {len(row)} columns, the header has {len(header)}")
        for name, cell in zip(header, row):
            if name in text:
                columns[name].append(cell)
                continue
            try:
                columns[name].append(float(cell) if cell != "" else math.nan)
            except ValueError:
                fail(f"{path}:{line_number}: column {name}: '{cell[:40]}' is not a number")
    for required in ("time_s", "roll_deg", "pitch_deg", "yaw_deg"):
        if required not in columns:
            fail(f"{path}: no column {required} (not a magsim loop log)")
    return columns


def cumulative(values, interval_s):
    """Running sum of |value|·interval (the first sample starts the integral at zero)."""
    total, out = 0.0, []
    for v in values:
        out.append(total)
        if not math.isnan(v):
            total += abs(v) * interval_s
    return out


def unwrapped_breaks(values):
    """The angles with a NaN inserted where they wrap at ±180° (a jump > 180° between samples), so the
    line is broken there instead of crossing the panel."""
    out = []
    for i, v in enumerate(values):
        if i and abs(v - values[i - 1]) > 180.0:
            out.append(math.nan)
        out.append(v)
    return out


def unwrapped_breaks_times(times, values):
    """The times matching unwrapped_breaks(values) (the NaN's time repeats its neighbour's)."""
    out = []
    for i, v in enumerate(values):
        if i and abs(v - values[i - 1]) > 180.0:
            out.append(times[i])
        out.append(times[i])
    return out


def mode_spans(times, modes, end_s):
    """[(name, start, end)] of consecutive equal values of the mode column; the last runs to end_s."""
    spans = []
    for t, name in zip(times, modes):
        if spans and spans[-1][0] == name:
            continue
        if spans:
            spans[-1][2] = t
        spans.append([name, t, end_s])
    return [tuple(s) for s in spans]


def command_steps(commands, end_s, key):
    """The commanded angle `key` as a step function over [0, end_s]: (times, values)."""
    ordered = sorted(commands, key=lambda c: c["time_s"])
    times, values = [], []
    for i, c in enumerate(ordered):
        start = 0.0 if i == 0 else c["time_s"]
        stop = ordered[i + 1]["time_s"] if i + 1 < len(ordered) else end_s
        times += [start, max(start, stop)]
        values += [c[key], c[key]]
    return times, values


def effort_note(interval_s, step_s):
    """(exact, note): whether the cumulative sums of the logged values are summary.json's integrals (a
    log row per step), and what the effort panels say about it."""
    if abs(interval_s - step_s) <= 1e-9 * step_s:
        return True, "exact: a log row per step, the curves end on summary.json's integrals"
    return False, (f"APPROXIMATE curves: a log row every {interval_s:g} s, steps of {step_s:g} s; "
                   f"★ = summary.json's exact total\n(--set output.log_interval_s={step_s:g} gives the exact curve)")


def load_summary(directory):
    summary_path = os.path.join(directory, "summary.json")
    try:
        with open(summary_path) as f:
            return summary_path, json.load(f)
    except OSError as e:
        fail(f"{summary_path}: {e.strerror} (is this a magsim run directory?)")
    except json.JSONDecodeError as e:
        fail(f"{summary_path}:{e.lineno}: not valid JSON ({e.msg})")


def main(argv):
    if len(argv) not in (1, 3) or (len(argv) == 3 and argv[1] != "--output"):
        fail("usage: plot_run.py RUN_DIR [--output FILE.png]")
    directory = argv[0]
    output = argv[2] if len(argv) == 3 else os.path.join(directory, "run.png")
    summary_path, summary = load_summary(directory)
    try:
        scenario = summary["scenario"]     # the configuration as read (the YAML's keys and units)
        resolved = summary["resolved"]     # what it resolved to (epoch, orbit, model files)
        interval_s = scenario["output"]["log_interval_s"]
        step_s = scenario["step_s"]
        duration_s = scenario["duration_s"]
        loops = summary["loops"]
    except (KeyError, TypeError) as e:
        fail(f"{summary_path}: no key {e} (not a magsim run summary)")
    if not interval_s:
        fail(f"{summary_path}: the run wrote no loop logs (output.log_interval_s = 0)")
    logs = [read_log(os.path.join(directory, loop["name"] + ".csv")) for loop in loops]

    fig = plt.figure(figsize=(FIGURE_WIDTH_IN, FIGURE_HEIGHT_IN))
    grid = fig.add_gridspec(4, 3, height_ratios=[3, 3, 3, 1.4], left=0.06, right=0.98, top=0.93, bottom=0.05,
                            hspace=0.45, wspace=0.22)
    first = fig.add_subplot(grid[0, 0])
    axes = [[first if (r, c) == (0, 0) else fig.add_subplot(grid[r, c], sharex=first) for c in range(3)] for r in range(3)]
    timeline = fig.add_subplot(grid[3, :], sharex=first)
    attitude = axes[0]
    effort = axes[1]
    dipole_ax, wheel_ax, rate_ax = axes[2]
    # With a row per step the sums of the logged (held) values are summary.json's integrals to the logs'
    # digits; with coarser logs they are only indicative (they miss or overweight the fast kick at t = 0).
    exact, note = effort_note(interval_s, step_s)
    style = "-" if exact else "--"
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (loop, log) in enumerate(zip(loops, logs)):
        colour = colours[i % len(colours)]
        t = log["time_s"]
        label = f'{loop["name"]}: {loop.get("model", "")}'.rstrip(": ")
        if loop.get("status", "ok") != "ok":
            label += f' ({loop["status"]})'
        for ax, key in zip(attitude, ("roll_deg", "pitch_deg", "yaw_deg")):
            broken = unwrapped_breaks(log[key])
            times = unwrapped_breaks_times(t, log[key])
            ax.plot(times, broken, color=colour, label=label, linewidth=1.0)
        applied = loop.get("effort_applied_Nms", [math.nan] * 3)
        for ax, key, total in zip(effort, ("T_x_Nm", "T_y_Nm", "T_z_Nm"), applied):
            if key in log:
                ax.plot(t, cumulative(log[key], interval_s), style, color=colour, linewidth=1.0,
                        label=f'{loop["name"]}: {total:.4g}')
                if not exact:
                    ax.plot([t[-1]], [total], "*", color=colour, markersize=9)
        # summary.json's dipole effort sums |m_x| + |m_y| + |m_z|; m_y is logged with the sensor columns.
        parts = [log[k] for k in ("m_x_Am2", "m_y_Am2", "m_z_Am2") if k in log]
        dipole = [sum(abs(v) for v in row if not math.isnan(v)) for row in zip(*parts)]
        total = loop.get("dipole_effort_Am2s", math.nan)
        dipole_ax.plot(t, cumulative(dipole, interval_s), style, color=colour, linewidth=1.0,
                       label=f'{loop["name"]}: {total:.4g}')
        if not exact:
            dipole_ax.plot([t[-1]], [total], "*", color=colour, markersize=9)
        wheel_ax.plot(t, log.get("h_wheel_Nms", [math.nan] * len(t)), color=colour, label=label, linewidth=1.0)
        rate = [math.sqrt(x * x + y * y + z * z) for x, y, z in zip(log["w_x_deg_s"], log["w_y_deg_s"], log["w_z_deg_s"])]
        rate_ax.plot(t, rate, color=colour, label=label, linewidth=1.0)

    for ax, key in zip(attitude, ("roll_deg", "pitch_deg", "yaw_deg")):
        times, values = command_steps(scenario.get("commands", []), duration_s, key)
        ax.plot(times, values, color="grey", linestyle=":", linewidth=1.2, label="command")
    titles = [(attitude[0], "roll [deg]"), (attitude[1], "pitch [deg]"), (attitude[2], "yaw [deg]"),
              (effort[0], "roll effort ∫|T_x| dt [N·m·s]"), (effort[1], "pitch effort ∫|T_y| dt [N·m·s]"),
              (effort[2], "yaw effort ∫|T_z| dt [N·m·s]"), (dipole_ax, "dipole effort ∫Σ|m_i| dt [A·m²·s]"),
              (wheel_ax, "wheel momentum h [N·m·s]"), (rate_ax, "|w_BI_B| [deg/s]")]
    for ax, ylabel in titles:
        ax.set_ylabel(ylabel, fontsize=9)
        ax.grid(True, alpha=0.3)
    if all(r > 0 for line in rate_ax.get_lines() for r in line.get_ydata() if not math.isnan(r)):
        rate_ax.set_yscale("log")
    for ax in list(effort) + [dipole_ax]:
        ax.legend(fontsize=7, title="summary.json", title_fontsize=7)
        ax.set_title(note, fontsize=7, color="black" if exact else "tab:red")
    attitude[0].legend(fontsize=7)

    # Flight modes: each loop's sequence as shaded spans on the timeline; the time panels are shaded
    # with the first loop's modes (every loop flies the same sequence, at its own times).
    names = []
    if all("mode" in log for log in logs):
        for log in logs:
            for name in log["mode"]:
                if name not in names:
                    names.append(name)
        for row, (loop, log) in enumerate(zip(loops, logs)):
            for name, start, end in mode_spans(log["time_s"], log["mode"], log["time_s"][-1]):
                colour = MODE_COLOURS[names.index(name) % len(MODE_COLOURS)]
                timeline.broken_barh([(start, max(end - start, 0.0))], (row - 0.4, 0.8), color=colour, alpha=0.6)
                if row == 0:
                    for ax in [a for r in axes[:3] for a in r]:
                        ax.axvspan(start, end, color=colour, alpha=0.08, linewidth=0)
        handles = [plt.Rectangle((0, 0), 1, 1, color=MODE_COLOURS[i % len(MODE_COLOURS)], alpha=0.6) for i in range(len(names))]
        timeline.legend(handles, names, fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=len(names), frameon=False)
        timeline.set_yticks(range(len(loops)))
        timeline.set_yticklabels([loop["name"] for loop in loops], fontsize=7)
        timeline.set_ylim(-0.6, len(loops) - 0.4)
    else:
        timeline.text(0.5, 0.5, "no flight modes in this run", ha="center", va="center", transform=timeline.transAxes,
                      fontsize=8, color="grey")
        timeline.set_yticks([])
    timeline.set_xlim(0, duration_s)
    timeline.set_xlabel("time [s]")
    orbit = resolved.get("orbit", {})
    where = ", ".join(([f'{orbit["altitude_km"]:g} km'] if "altitude_km" in orbit else []) +
                      ([f'i = {orbit["inclination_deg"]:.2f}°'] if "inclination_deg" in orbit else []))
    fig.suptitle(f'magsim run {os.path.basename(os.path.normpath(directory))}: {resolved.get("epoch_utc", "")}'
                 f'{", " + where if where else ""}, truth {resolved.get("truth_model", "")}', fontsize=11)
    # Written beside the target and renamed: a failed draw never leaves half a PNG.
    temporary = output + ".tmp.png"
    try:
        fig.savefig(temporary, dpi=DPI)
        os.replace(temporary, output)
    except OSError as e:
        if os.path.exists(temporary):
            os.remove(temporary)
        fail(f"{output}: {e.strerror}")
    print("wrote", output)


if __name__ == "__main__":
    main(sys.argv[1:])
