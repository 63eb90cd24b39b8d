#!/usr/bin/python3
"""Draws the PNG figures of one `magsim study` output directory (CSV + summary.json).

Usage: scripts/plot_study.py results/<study> [more directories]
Needs Debian's python3-matplotlib; uses the Agg backend (no display). Figures are written beside
the CSV files and named after the paper figures they correspond to.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODELS = ["simplified_dipole", "centered_dipole", "dipole", "quadrupole", "octupole", "sedecimupole", "reference"]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [r[k] for r in rows] for k in rows[0]} if rows else {}


def floats(values):
    return [float(v) for v in values]


def save(fig, directory, name):
    path = os.path.join(directory, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("wrote", path)


def table2_verification(d, s):
    t = read_csv(os.path.join(d, "table2.csv"))
    labels, values = [], {}
    for i, model in enumerate(t["model"]):
        key = f'{t["site"][i]}\n{float(t["altitude_km"][i]):g} km'
        if key not in labels:
            labels.append(key)
        values.setdefault(model, []).append(float(t["total_diff_nT"][i]))
    fig, ax = plt.subplots(figsize=(7, 4))
    width = 0.8 / len(values)
    for k, (model, v) in enumerate(values.items()):
        ax.bar([i + k * width for i in range(len(labels))], v, width, label=model)
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(labels))], labels)
    ax.set_ylabel("|B| − |B| of WMM2010 [nT]")
    ax.set_title("Table 2: reference models vs WMM2010 at 2014.0")
    ax.legend()
    save(fig, d, "table2_total_difference.png")


def models_along_orbit(d, s):
    for orbit in s["results"]["orbits"]:
        t = read_csv(os.path.join(d, orbit["file"]))
        inc = orbit["inclination_deg"]
        time_min = [x / 60 for x in floats(t["time_s"])]
        fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
        for ax, comp, label in zip(axes, ["_Bx_O_nT", "_By_O_nT", "_Bz_O_nT", "_total_nT"], ["x_O", "y_O", "z_O", "|B|"]):
            for m in MODELS:
                ax.plot(time_min, floats(t[m + comp]), label=m, lw=1.0 if m != "reference" else 2.0)
            ax.set_ylabel(f"B {label} [nT]")
        axes[0].legend(fontsize=7, ncol=4)
        axes[0].set_title(f"Figs. 2-3: field in the orbital frame, 500 km, i = {inc:g}°")
        axes[-1].set_xlabel("time from the ascending node [min]")
        save(fig, d, f"fig2_3_components_i{inc:g}.png")
        fig, ax = plt.subplots(figsize=(8, 4))
        for m in MODELS[:-1]:
            ax.plot(time_min, floats(t[m + "_error_percent"]), label=m)
        ax.set_xlabel("time from the ascending node [min]")
        ax.set_ylabel("relative intensity error [%]")
        ax.set_title(f"Fig. 5: intensity error vs reference, i = {inc:g}°")
        ax.legend(fontsize=7)
        save(fig, d, f"fig5_error_i{inc:g}.png")


def inclination_sweep(d, s):
    t = read_csv(os.path.join(d, "inclination_sweep.csv"))
    inc = floats(t["inclination_deg"])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, stat in zip(axes, ["mean", "max"]):
        for m in MODELS[:-1]:
            ax.plot(inc, floats(t[f"{m}_{stat}_error_percent"]), marker="o", ms=3, label=m)
        ax.set_xlabel("inclination [deg]")
        ax.set_ylabel(f"{stat} relative intensity error [%]")
        ax.set_xticks(range(0, 181, 30))
    axes[0].set_title("Fig. 7: mean error over 30 orbits, 500 km")
    axes[1].set_title("Table 3 (max column), 0-180°")
    axes[0].legend(fontsize=7)
    save(fig, d, "fig7_inclination_sweep.png")


def altitude_sweep(d, s):
    t = read_csv(os.path.join(d, "altitude_sweep.csv"))
    h = floats(t["altitude_km"])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for m in MODELS:
        axes[0].plot(h, floats(t[m + "_mean_total_nT"]), label=m)
    for m in MODELS[:-1]:
        axes[1].plot(h, floats(t[m + "_mean_error_percent"]), label=m)
    axes[0].set_ylabel("orbit-mean intensity [nT]")
    axes[1].set_ylabel("orbit-mean relative intensity error [%]")
    axes[0].set_title(f"Fig. 8: intensity vs altitude, i = {s['results']['inclination_deg']:g}°")
    axes[1].set_title("Fig. 9: error vs altitude")
    for ax in axes:
        ax.set_xlabel("altitude [km]")
        ax.legend(fontsize=7)
    save(fig, d, "fig8_9_altitude_sweep.png")


def altitude_inclination(d, s):
    figure = {0.2: "fig10", 0.4: "fig11", 0.8: "fig12"}
    for snap in s["results"]["snapshots"]:
        t = read_csv(os.path.join(d, snap["file"]))
        h, i = floats(t["altitude_km"]), floats(t["inclination_deg"])
        hs, is_ = sorted(set(h)), sorted(set(i))
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        for ax, col, label in zip(axes, ["reference_total_nT", "simplified_dipole_error_percent"],
                                  ["reference |B| [nT]", "simplified dipole error [%]"]):
            grid = [[0.0] * len(is_) for _ in hs]
            for hv, iv, v in zip(h, i, floats(t[col])):
                grid[hs.index(hv)][is_.index(iv)] = v
            im = ax.pcolormesh(is_, hs, grid, shading="nearest", cmap="viridis")
            fig.colorbar(im, ax=ax, label=label)
            ax.set_xlabel("inclination [deg]")
            ax.set_ylabel("altitude [km]")
        f = snap["period_fraction"]
        axes[0].set_title(f"{figure.get(f, 'grid')}: reference intensity at {f:g} T")
        axes[1].set_title(f"simplified-dipole error at {f:g} T")
        save(fig, d, f"{figure.get(f, 'grid_f' + str(f))}_altitude_inclination.png")


def linear_vs_nonlinear(d, s):
    t = read_csv(os.path.join(d, "error_index.csv"))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, form in zip(axes, ["standard", "paper_printed"]):
        rows = [k for k, f in enumerate(t["form"]) if f == form]
        a = [float(t["angle_deg"][k]) for k in rows]
        for axis in ["roll", "pitch", "yaw", "total"]:
            ax.semilogy(a, [max(float(t[f"{axis}_mean_percent"][k]), 1e-4) for k in rows], marker="o", ms=3, label=axis)
        ax.set_xlabel("roll = pitch = yaw [deg]")
        ax.set_ylabel("mean error index, Eq. 23 [%]")
        ax.set_title(f"Fig. 14: {form.replace('_', ' ')} R_BO")
        ax.legend()
    save(fig, d, "fig14_error_index.png")
    tr = read_csv(os.path.join(d, "intensity_trace.csv"))
    fig, ax = plt.subplots(figsize=(8, 4))
    u = floats(tr["arg_latitude_deg"])
    ax.plot(u, floats(tr["total_NL_nT"]), lw=2, label="exact R_BO (any angle)")
    for k in tr:
        if k.startswith("total_L_"):
            ax.plot(u, floats(tr[k]), label="linearized, " + k[8:-3].replace("deg", "°"))
    ax.set_xlabel("argument of latitude [deg]")
    ax.set_ylabel("|B| in the body frame [nT]")
    ax.set_title("Fig. 13: intensity with the exact and the linearized rotation")
    ax.legend(fontsize=8)
    save(fig, d, "fig13_intensity_divergence.png")


def maneuver(d, s):
    t = read_csv(os.path.join(d, "responses.csv"))
    time = floats(t["time_s"])
    loops = [l["name"] for l in s["results"]["loops"]]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for name in loops:
        axes[0][0].plot(time, floats(t[name + "_roll_deg"]), label=name)
        axes[0][1].plot(time, floats(t[name + "_yaw_deg"]), label=name)
        axes[1][0].plot(time, floats(t[name + "_effort_roll_Nms"]), label=name)
        axes[1][1].plot(time, floats(t[name + "_effort_yaw_Nms"]), label=name)
    p = s["results"]["penalty_percent"]
    axes[0][0].set_ylabel("roll [deg]")
    axes[0][1].set_ylabel("yaw [deg]")
    axes[1][0].set_ylabel("∫|τ_x| dt [N·m·s]")
    axes[1][1].set_ylabel("∫|τ_z| dt [N·m·s]")
    axes[0][0].set_title("Fig. 15: roll response")
    axes[0][1].set_title("Fig. 15: yaw response")
    axes[1][0].set_title(f"Fig. 16: roll effort (dipole penalty {p['roll']:+.1f} %)")
    axes[1][1].set_title(f"Fig. 16: yaw effort (dipole penalty {p['yaw']:+.1f} %)")
    for ax in axes.flat:
        ax.legend(fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    save(fig, d, "fig15_16_maneuver.png")


def truncation(d, s):
    for name in os.listdir(d):
        if not (name.endswith(".csv") and "_step" in name):
            continue
        t = read_csv(os.path.join(d, name))
        step = float(name.split("_step")[1][:-5])
        k = [x / step for x in floats(t["time_s"])]
        degrees = sorted({int(c[3:].split("_")[0]) for c in t if c.startswith("deg")}, reverse=True)
        fig, axes = plt.subplots(len(degrees) + 1, 1, figsize=(8, 2.2 * (len(degrees) + 1)), sharex=True)
        for c in ["Bx_I_nT", "By_I_nT", "Bz_I_nT", "total_nT"]:
            axes[0].plot(k, floats(t[c]), label=c.replace("_nT", ""))
        axes[0].set_ylabel("B [nT]")
        axes[0].set_title(f"{name[:-4]}: degree-12 field in I (their Fig. 2) and B_12 − B_N (Figs. 3-6)")
        axes[0].legend(fontsize=7, ncol=4)
        for ax, n in zip(axes[1:], degrees):
            for c in ["dBx", "dBy", "dBz"]:
                ax.plot(k, floats(t[f"deg{n}_{c}_I_nT"]), label=c)
            ax.set_ylabel(f"12 − {n} [nT]")
            ax.legend(fontsize=7, ncol=3)
        axes[-1].set_xlabel(f"sample ({step:g} s steps)")
        save(fig, d, name[:-4] + ".png")
    st = read_csv(os.path.join(d, "truncation_stats.csv"))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for case in sorted(set(st["case"])):
        rows = [i for i, c in enumerate(st["case"]) if c == case and st["step_s"][i] == st["step_s"][0]]
        deg = [int(st["degree"][i]) for i in rows]
        for comp, ls in zip(["x", "y", "z"], ["-", "--", ":"]):
            axes[0].semilogy(deg, [float(st[f"std_dB{comp}_I_nT"][i]) for i in rows], ls, marker="o", label=f"{case} {comp}")
        axes[1].semilogy(deg, [float(st["max_amplitude_error_percent"][i]) for i in rows], marker="o", label=case)
    axes[0].set_ylabel("std of B_12 − B_N per component [nT]")
    axes[0].set_title("their Fig. 7: standard deviation vs degree")
    axes[1].set_ylabel("max amplitude error [%]")
    axes[1].set_title("their Fig. 8: max | |B_12| − |B_N| | / |B_12|")
    for ax in axes:
        ax.set_xlabel("degree N")
        ax.legend(fontsize=7)
    save(fig, d, "truncation_std_and_amplitude.png")


def degree_cost(d, s):
    t = read_csv(os.path.join(d, "degree_cost.csv"))
    deg = floats(t["degree"])
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.semilogy(deg[:-1], floats(t["mean_intensity_error_percent"])[:-1], marker="o", label="mean intensity error")
    ax.semilogy(deg[:-1], floats(t["max_intensity_error_percent"])[:-1], marker="s", label="max intensity error")
    ax.set_xlabel("degree N")
    ax.set_ylabel("error vs full IGRF-14 [%]")
    ax2 = ax.twinx()
    ax2.plot(deg, floats(t["single_ns_per_eval"]), "k--", label="ns / evaluation (single point)")
    ax2.plot(deg, floats(t["batch_ns_per_eval"]), "k:", label="ns / evaluation (batch)")
    ax2.set_ylabel("ns per evaluation")
    ax.set_title("Accuracy vs cost, 500 km, 60°")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="center right")
    save(fig, d, "degree_cost.png")


def detumble_gain(d, s):
    groups = s["results"]["groups"]
    incs = sorted({g["inclination_deg"] for g in groups})
    limits = []
    for g in groups:
        if g["rod_limit_Am2"] not in limits:
            limits.append(g["rod_limit_Am2"])
    fig, axes = plt.subplots(2, len(limits), figsize=(6 * len(limits), 8), sharex=True, squeeze=False)
    for col, limit in enumerate(limits):
        lim_text = "unlimited rods" if limit is None else f"rods ±{limit:g} A·m²"
        for variant, ls in [("classic", "--"), ("normalized", "-")]:
            for inc in incs:
                rows = [g for g in groups if g["variant"] == variant and g["rod_limit_Am2"] == limit
                        and g["inclination_deg"] == inc]
                ratio = [g["gain_ratio"] for g in rows]
                med = [g["median_detumble_time_s"] / 3600 if g["median_detumble_time_s"] is not None else float("nan")
                       for g in rows]
                axes[0][col].semilogx(ratio, med, ls, marker="o", label=f"{variant}, i = {inc:g}°")
                axes[1][col].semilogx(ratio, [100 * g["never_detumbled_fraction"] for g in rows], ls, marker="o",
                                      label=f"{variant}, i = {inc:g}°")
        for g in groups:
            if g["variant"] == "bang_bang" and g["rod_limit_Am2"] == limit and g["median_detumble_time_s"] is not None:
                axes[0][col].axhline(g["median_detumble_time_s"] / 3600, color="grey", lw=0.8)
        axes[0][col].axvline(1.0, color="k", lw=0.8)
        axes[0][col].set_title(f"median detumble time, {lim_text} (grey: bang-bang)")
        axes[0][col].set_ylabel("median detumble time [h] (cases that detumbled)")
        axes[1][col].set_ylabel("never detumbled [%]")
        axes[1][col].set_xlabel("k / k*  (k* = 2 n (1 + sin ξ_m) J_min)")
        axes[0][col].legend(fontsize=7)
    save(fig, d, "detumble_gain.png")


SWEEP_LABELS = {"noise_nT": "magnetometer noise 1σ [nT]", "misalignment_deg": "magnetometer misalignment [°] (each axis)",
                "attitude_noise_deg": "attitude-knowledge noise 1σ [°]"}
SWEEP_COLORS = {"dipole": "tab:red", "igrf": "tab:blue", "mag": "tab:green"}


def sensor_sweep(d, s):
    orbits = s["results"]["orbits"]
    swept = [sw["swept"] for sw in orbits[0]["sweeps"]]

    def value(x):
        return float("nan") if x is None else x

    def panels(title, name, ylabel, draw):
        """One figure: a row per orbit, a column per swept key; draw(ax, values, sweep) fills a panel."""
        fig, axes = plt.subplots(len(orbits), len(swept), figsize=(5 * len(swept), 3.8 * len(orbits)), squeeze=False)
        fig.suptitle(title)
        for r, o in enumerate(orbits):
            for c, sw in enumerate(o["sweeps"]):
                ax = axes[r][c]
                v = [x["value"] for x in sw["values"]]
                draw(ax, v, sw)
                nonzero = [x for x in v if x > 0]
                if nonzero:
                    ax.set_xscale("symlog", linthresh=min(nonzero))  # the ideal value 0 stays on the axis
                    ax.set_xlim(-0.2 * min(nonzero), 1.3 * max(nonzero))
                ax.set_xlabel(SWEEP_LABELS.get(sw["swept"], sw["swept"]))
                ax.set_ylabel(ylabel)
                ax.set_title(f"{o['name']} ({o['inclination_deg']:.1f}°)", fontsize=9)
                ax.legend(fontsize=7)
        save(fig, d, name)

    def penalty(ax, v, sw):  # median line, p25-p75 band, min-max bars
        for loop in ("dipole", "mag"):
            dist = [x[f"{loop}_vs_igrf"]["roll_yaw_penalty_percent"] for x in sw["values"]]
            ax.plot(v, [value(q["median"]) for q in dist], marker="o", color=SWEEP_COLORS[loop], label=loop)
            ax.fill_between(v, [value(q["p25"]) for q in dist], [value(q["p75"]) for q in dist],
                            color=SWEEP_COLORS[loop], alpha=0.25)
            ax.vlines(v, [value(q["min"]) for q in dist], [value(q["max"]) for q in dist], color=SWEEP_COLORS[loop], lw=0.8)
        ax.axhline(0.0, color="k", lw=0.6)
        if sw["swept"] == "noise_nT":
            ax.set_yscale("symlog", linthresh=10.0)  # high noise: penalties of thousands of percent

    def convergence(ax, v, sw):
        for k, loop in enumerate(("dipole", "igrf", "mag")):
            ax.plot(v, [100 * x["converged_fraction"][loop] - 1.5 + 1.5 * k for x in sw["values"]], marker="o",
                    color=SWEEP_COLORS[loop], label=loop)  # offsets of ±1.5 points keep equal curves visible
        ax.set_ylim(-5, 105)

    def torque_error(ax, v, sw):
        for loop in ("dipole", "igrf", "mag"):
            # round-off zeros (igrf with the exact field, mag with an ideal sensor) sit on the floor
            ax.plot(v, [max(value(x["torque_error_Nms_median"][loop]), 1e-6) for x in sw["values"]], marker="o",
                    color=SWEEP_COLORS[loop], label=loop)
        ax.set_yscale("log")
        ax.set_ylim(5e-7, None)

    panels("roll+yaw effort penalty against the igrf loop (median, p25–p75, min–max over the seeds)",
           "sensor_sweep_penalty.png", "penalty vs igrf [%]", penalty)
    panels("runs converged within the tolerance at the end (%)", "sensor_sweep_convergence.png", "converged [%]",
           convergence)
    panels("median torque error ∫|τ_applied − T_c| dt: what each loop's allocation failed to deliver",
           "sensor_sweep_torque_error.png", "torque error [N·m·s] (floor 1e-6)", torque_error)


def grid_model_labels(names):
    """Short tick labels for the on-board models of the grid studies (degree_N → N)."""
    short = {"simplified_dipole": "SD", "centered_dipole": "CD", "reference": "ref"}
    return [short.get(n, n.replace("degree_", "")) for n in names]


def degree_penalty(d, s):
    t = read_csv(os.path.join(d, "degree_penalty.csv"))
    groups = list(dict.fromkeys(t["inclination_deg"]))
    models = list(dict.fromkeys(t["model"]))

    def col(group, key):
        return [float(v) if v != "" else float("nan")
                for g, v in zip(t["inclination_deg"], t[key]) if g == group]

    n = len(groups)
    cols = 3
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 3.4 * rows), squeeze=False, sharey=True)
    fig.suptitle("roll+yaw effort penalty against the full model flown on board: median, p25–p75 (box), p5–p95 (bars)")
    x = list(range(len(models)))
    for k, g in enumerate(groups):
        ax = axes[k // cols][k % cols]
        med, p25, p75 = col(g, "penalty_median_percent"), col(g, "penalty_p25_percent"), col(g, "penalty_p75_percent")
        p5, p95 = col(g, "penalty_p5_percent"), col(g, "penalty_p95_percent")
        ax.vlines(x, p5, p95, color="tab:gray", lw=1)
        ax.bar(x, [b - a for a, b in zip(p25, p75)], bottom=p25, color="tab:blue", alpha=0.5, width=0.6)
        ax.plot(x, med, "k_", markersize=10)
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_yscale("symlog", linthresh=0.1)
        ax.set_xticks(x, grid_model_labels(models), fontsize=7)
        ax.set_title("all orbits" if g == "all" else f"inclination {g}°", fontsize=9)
        ax.set_ylabel("penalty [%]")
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].axis("off")
    save(fig, d, "degree_penalty_distribution.png")

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4))
    for g in groups:
        style = dict(color="k", lw=2) if g == "all" else dict(lw=0.9)
        a1.plot(x, [100 * v for v in col(g, "not_converged_fraction")], marker=".", label=g, **style)
        a2.plot(x, col(g, "settling_time_median_s"), marker=".", label=g, **style)
    a1.set_ylabel("not converged [% of runs]")
    a2.set_ylabel("median settling time (0.1° band) [s]")
    for a in (a1, a2):
        a.set_xticks(x, grid_model_labels(models), fontsize=7)
        a.set_xlabel("on-board model (SD simplified dipole, CD centered dipole, N degree, ref truth)")
        a.legend(title="inclination [°]", fontsize=7)
    save(fig, d, "degree_penalty_convergence.png")


def determination_vs_model(d, s):
    t = read_csv(os.path.join(d, "determination_vs_model.csv"))
    sets = list(dict.fromkeys(t["sensors"]))
    models = list(dict.fromkeys(t["model"]))
    x = list(range(len(models)))

    def col(sensors, key):
        return [float(v) if v != "" else float("nan") for g, v in zip(t["sensors"], t[key]) if g == sensors]

    fig, axes = plt.subplots(1, 3, figsize=(16, 4.2))
    for k, sensors in enumerate(sets):
        c = f"C{k}"
        axes[0].plot(x, col(sensors, "determination_rms_median_deg"), marker="o", color=c, label=f"{sensors} median")
        axes[0].plot(x, col(sensors, "determination_rms_p95_deg"), ls="--", color=c, label=f"{sensors} p95")
        axes[1].plot(x, col(sensors, "pointing_rms_after_settle_median_deg"), marker="o", color=c, label=f"{sensors} median")
        axes[1].plot(x, [100 * v for v in col(sensors, "not_converged_fraction")], ls=":", color=c,
                     label=f"{sensors} not converged [%]")
        axes[2].plot(x, col(sensors, "penalty_median_percent"), marker="o", color=c, label=sensors)
    axes[0].set_ylabel("determination error RMS [°]")
    axes[0].set_yscale("log")
    axes[1].set_ylabel("pointing RMS after settling [°]; not converged [%]")
    axes[1].set_yscale("log")
    axes[2].set_ylabel("median roll+yaw effort penalty [%]")
    axes[2].set_yscale("symlog", linthresh=0.1)
    for a in axes:
        a.set_xticks(x, grid_model_labels(models), fontsize=7)
        a.set_xlabel("on-board model (SD, CD, degree N, ref = truth)")
        a.legend(fontsize=7)
    save(fig, d, "determination_vs_degree.png")

    runs = read_csv(os.path.join(d, "determination_runs.csv"))
    fig, axes = plt.subplots(1, len(sets), figsize=(6 * len(sets), 4), squeeze=False, sharey=True)
    for k, sensors in enumerate(sets):
        ax = axes[0][k]
        for j, model in enumerate(["degree_4", "degree_6", "degree_8", "reference"]):
            pts = [(float(b), float(e)) for sn, m, b, e in zip(runs["sensors"], runs["model"], runs["beta_deg"],
                                                               runs["determination_rms_deg"])
                   if sn == sensors and m == model and e != ""]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=12, color=f"C{j}", label=model)
        ax.set_yscale("log")
        ax.set_xlabel("β angle at the epoch [°]")
        ax.set_ylabel("determination error RMS [°]")
        ax.set_title(sensors, fontsize=9)
        ax.legend(fontsize=7)
    save(fig, d, "determination_vs_beta.png")

PLOTS = {f.__name__: f for f in [table2_verification, models_along_orbit, inclination_sweep, altitude_sweep, altitude_inclination,
                                 linear_vs_nonlinear, maneuver, truncation, degree_cost, detumble_gain,
                                 sensor_sweep, degree_penalty, determination_vs_model]}


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    for d in argv[1:]:
        path = os.path.join(d, "summary.json")
        if not os.path.isfile(path):
            sys.exit(f"plot_study.py: {path}: no summary.json (run `magsim study` first)")
        with open(path) as f:
            summary = json.load(f)
        PLOTS[summary["study"]](d, summary)


if __name__ == "__main__":
    main(sys.argv)
