#!/usr/bin/env python3
"""Figures, statistics and report.md of `tovsim reproduce` (Debian's python3-matplotlib, numpy,
scipy). Reads only the files tovsim wrote into DIR; writes DIR/figures/*.png and *.pdf,
DIR/stats.json and DIR/report.md.

    python3 renders/plot_figures.py DIR [--part scene|studies | --staged] [--jobs N] [--summary FILE]

Without --part, everything. The "scene" part reads only the direct parts' files (fig2, fig3, exp1,
the sweeps); the "studies" part (the study figures, stats.json and report.md, which reads the scene
part's identify.json) comes after them. --summary: the summary to read instead of DIR/summary.json.
--staged, as `tovsim reproduce` runs it from its start: imports, then on a line "scene" on standard
input draws the scene part from --summary (the direct parts' summary: DIR/summary.json appears
only once every part is done), and on a line "studies" the studies part from DIR/summary.json;
at the end of input before either, exit status 3. --jobs: processes for the studies part's two
groups of figures (default: 2 where there are 2 cores).
"""
import argparse
import csv
import json
import math
import os
import signal
import sys
import traceback

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats as sstats  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_cues  # noqa: E402
import plot_sweep  # noqa: E402

PATHS = ["T1", "T2", "T3"]
COLOURS = {"unguided": "#4c72b0", "guided": "#dd8452"}
DPI = 130  # the PNGs'
NUMBER_WORDS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(v):
    return float(v) if v not in ("", None) else math.nan


def save(fig, out, name):
    os.makedirs(os.path.join(out, "figures"), exist_ok=True)
    # The tight bounding box once, for both files: savefig("tight") lays the figure out again for
    # each to find it.
    fig.set_dpi(DPI)
    renderer = fig.canvas.get_renderer()
    with renderer._draw_disabled():
        fig.draw(renderer)
    bbox = fig.get_tightbbox(renderer).padded(plt.rcParams["savefig.pad_inches"])
    for ext in ("png", "pdf"):
        # No creation date in the PDF: two runs on the same data write the same bytes.
        meta = {"CreationDate": None} if ext == "pdf" else {}
        fig.savefig(os.path.join(out, "figures", f"{name}.{ext}"), dpi=DPI, bbox_inches=bbox, metadata=meta)
    plt.close(fig)


def quat_to_R(w, x, y, z):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def figure2(out):
    r = rows(os.path.join(out, "fig2", "fig2.csv"))
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.8), gridspec_kw={"width_ratios": [1.1, 1]})
    picks = np.linspace(0, len(r) - 1, 7).astype(int)
    t = np.linspace(0, 2 * np.pi, 100)
    for i in picks:
        p = r[i]
        ex, ez, tx, tz = num(p["elbow_x_m"]), num(p["elbow_z_m"]), num(p["tcp_x_m"]), num(p["tcp_z_m"])
        ax.plot([0, ex, tx], [0, ez, tz], "-o", color="0.45", lw=2, ms=4)
        a1 = np.array([num(p["axis1_x"]), num(p["axis1_z"])])
        a2 = np.array([num(p["axis2_x"]), num(p["axis2_z"])])
        scale = 0.12
        e = scale * (np.outer(a1, np.cos(t)) + np.outer(a2, np.sin(t)))
        ax.plot(tx + e[0], tz + e[1], color="#2a9d8f", lw=1.2)
        ax.plot([tx - scale * a1[0], tx + scale * a1[0]], [tz - scale * a1[1], tz + scale * a1[1]], color="#2a9d8f", lw=0.8)
        ax.plot([tx - scale * a2[0], tx + scale * a2[0]], [tz - scale * a2[1], tz + scale * a2[1]], color="#2a9d8f", lw=0.8)
        rad = num(p["radius"]) * scale
        ax.annotate("", xy=(tx, tz + rad), xytext=(tx, tz), arrowprops=dict(arrowstyle="->", color="#e76f51", lw=1.6))
    xs = [num(p["tcp_x_m"]) for p in r]
    zs = [num(p["tcp_z_m"]) for p in r]
    ax.plot(xs, zs, ":", color="red", lw=2, label="end-effector path")
    ax.plot([], [], color="#2a9d8f", label="velocity manipulability ellipse (x0.12)")
    ax.plot([], [], color="#e76f51", label="TOV radius a(s) along the motion")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title("2-link arm on a vertical line")
    ax.legend(loc="lower left", fontsize=8)
    s = [num(p["s"]) for p in r]
    ax2.plot(s, [num(p["radius"]) for p in r], color="#e76f51", label="a(s) = 1/|J^-1 u|")
    ax2.plot(s, [math.hypot(num(p["axis1_x"]), num(p["axis1_z"])) for p in r], "--", color="#2a9d8f", label="major semi-axis")
    ax2.plot(s, [math.hypot(num(p["axis2_x"]), num(p["axis2_z"])) for p in r], ":", color="#2a9d8f", label="minor semi-axis")
    ax2.set_xlabel("s")
    ax2.set_ylabel("m/s per rad/s")
    ax2.set_title("ellipse axes and TOV radius along the path")
    ax2.legend(fontsize=8)
    save(fig, out, "fig2_planar_line")


def fig3_curves(out):
    """Grasp position x (m), mean TOV radius and joint-velocity integral (rad) of the feasible rows."""
    r = [p for p in rows(os.path.join(out, "fig3", "fig3.csv")) if p["feasible"] == "1"]
    if not r:
        raise SystemExit("fig3: no feasible grasp position on the half circle")
    x = np.array([num(p["grasp_x_m"]) for p in r])
    a = np.array([num(p["avg_radius"]) for p in r])
    j = np.array([num(p["joint_velocity_integral_rad"]) for p in r])
    return x, a, j


def fig3_optima(out):
    x, a, j = fig3_curves(out)
    return {"argmax_mean_radius_x": float(x[np.argmax(a)]), "argmin_joint_velocity_integral_x": float(x[np.argmin(j)])}


def figure3(out):
    x, a, j = fig3_curves(out)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(x, a, color="#2a9d8f", label="mean TOV radius (left axis)")
    ax.axvline(x[np.argmax(a)], color="#2a9d8f", ls="--", lw=1)
    ax.set_xlabel("grasp position along the rectangle's top edge (m)")
    ax.set_ylabel("mean a(s)")
    ax2 = ax.twinx()
    ax2.plot(x, j, color="#e76f51", label="joint-velocity integral (right axis)")
    ax2.axvline(x[np.argmin(j)], color="#e76f51", ls=":", lw=1.5)
    ax2.set_ylabel("integral of |dq/ds| ds (rad)")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper center")
    ax.set_title("2-link arm, rectangle on a half circle: the two optima nearly coincide")
    save(fig, out, "fig3_planar_arc")


def figure4(out):
    r = rows(os.path.join(out, "exp1", "trace_0_guided.csv"))
    t = [num(p["t_s"]) for p in r]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, [num(p["H"]) for p in r], color="#264653", label="H (left axis)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("H")
    ax2 = ax.twinx()
    ax2.plot(t, [num(p["joint_velocity_integral_rad"]) for p in r], color="#e76f51", label="joint-velocity integral (right axis)")
    ax2.set_ylabel("rad")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8)
    ax.set_title("Experiment 1: passively following the cues (T1)")
    save(fig, out, "fig4_exp1")


def ablation(out):
    r = rows(os.path.join(out, "exp1", "ablation.csv"))
    t = [num(p["t_s"]) for p in r]
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    ax.plot(t, [num(p["angle_between_gradients_deg"]) for p in r], color="#6d597a", label="6-D")
    ax.plot(t, [num(p["translation_angle_deg"]) for p in r], "--", color="#6d597a", label="translation part")
    ax.plot(t, [num(p["rotation_angle_deg"]) for p in r], ":", color="#6d597a", label="rotation part")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("degrees")
    ax.set_title("angle between the exact and the eq. (16) gradient")
    ax.legend(fontsize=8)
    ax2.plot(t, [num(p["H_exact_run"]) for p in r], color="#264653", label="cue from the exact gradient")
    ax2.plot(t, [num(p["H_paper_run"]) for p in r], "--", color="#e9c46a", label="cue from eq. (16)")
    ax2.set_xlabel("time (s)")
    ax2.set_ylabel("H")
    ax2.set_title("H while following each cue")
    ax2.legend(fontsize=8)
    save(fig, out, "ablation_gradient")


def trial_table(out, sub, path):
    return rows(os.path.join(out, sub, path, "trials.csv"))


def values(tr, condition, key, need):
    return [num(p[key]) for p in tr if p["condition"] == condition and all(p[k] == "1" for k in need)]


def figure5(out):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    width = 0.35
    for k, (key, need, label) in enumerate([("mean_joint_speed_rad_s", ["executed"], "mean joint speed (rad/s)"),
                                            ("H", ["admissible", "feasible"], "H")]):
        ax = axes[k]
        for c, cond in enumerate(["unguided", "guided"]):
            means, stds, ns = [], [], []
            for path in PATHS:
                v = values(trial_table(out, "exp2", path), cond, key, need)
                means.append(np.mean(v) if v else 0.0)
                stds.append(np.std(v, ddof=1) if len(v) > 1 else 0.0)
                ns.append(len(v))
            pos = np.arange(len(PATHS)) + (c - 0.5) * width
            ax.bar(pos, means, width, yerr=stds, capsize=4, color=COLOURS[cond], label=f"{cond}")
            for x, m, n in zip(pos, means, ns):
                ax.text(x, m, f"n={n}", ha="center", va="bottom", fontsize=7)
        ax.set_xticks(np.arange(len(PATHS)))
        ax.set_xticklabels(PATHS)
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    axes[0].set_title("mean joint speed over the post-grasp path")
    axes[1].set_title("H of the chosen grasp (feasible grasps)")
    fig.suptitle("Experiment 2: mean and standard deviation over the trials, without and with cues")
    save(fig, out, "fig5_exp2")


def figure6(out):
    """Per path: the chosen grasps over the box seen from above (object frame x-y) and from the
    side (x-z, with the approach axis of each grasp), and the post-grasp path (world y-z)."""
    fig, axes = plt.subplots(3, 3, figsize=(13, 10), gridspec_kw={"width_ratios": [1.3, 1.3, 1]})
    L, W, Hh = 0.20, 0.05, 0.05
    for r_i, path in enumerate(PATHS):
        tr = trial_table(out, "exp2", path)
        obj = rows(os.path.join(out, "exp2", path, "path.csv"))
        top, side, world = axes[r_i]
        top.add_patch(plt.Rectangle((-L / 2, -W / 2), L, W, fill=False, color="#1d3557", lw=1.5))
        side.add_patch(plt.Rectangle((-L / 2, -Hh / 2), L, Hh, fill=False, color="#1d3557", lw=1.5))
        side.axhline(-Hh / 2, color="0.6", lw=3)  # the table
        for p in tr:
            cond = p["condition"]
            t = np.array([num(p["grasp_x_m"]), num(p["grasp_y_m"]), num(p["grasp_z_m"])])
            R = quat_to_R(num(p["grasp_qw"]), num(p["grasp_qx"]), num(p["grasp_qy"]), num(p["grasp_qz"]))
            ok = p["feasible"] == "1" and p["admissible"] == "1"
            colour = COLOURS[cond]
            marker = "o" if ok else "x"
            top.scatter(t[0], t[1], color=colour, marker=marker, s=40, zorder=3)
            a = -0.05 * R[:, 2]
            side.plot([t[0], t[0] + a[0]], [t[2], t[2] + a[2]], color=colour, lw=1.5)
            side.scatter(t[0], t[2], color=colour, marker=marker, s=40, zorder=3)
        for ax in (top, side):
            ax.set_xlim(-0.13, 0.13)
            ax.set_aspect("equal")
        top.set_ylim(-0.05, 0.05)
        side.set_ylim(-0.04, 0.09)
        top.set_ylabel(f"{path}\ny in the object (m)")
        side.set_ylabel("z in the object (m)")
        cx, cy, cz = num(obj[0]["x_m"]), num(obj[0]["y_m"]), num(obj[0]["z_m"])
        world.plot([num(q["y_m"]) for q in obj], [num(q["z_m"]) for q in obj], ":", color="red", lw=2.5)
        world.add_patch(plt.Rectangle((cy - W / 2, cz - Hh / 2), W, Hh, fill=False, color="#1d3557", lw=1.5))
        world.set_aspect("equal")
        world.set_xlabel("world y (m)")
        world.set_ylabel("world z (m)")
        if r_i == 0:
            top.set_title("grasp positions, from above")
            side.set_title("from the side, with the approach axis")
            world.set_title("post-grasp path of the object centre")
    for ax in axes[-1, :2]:
        ax.set_xlabel("x along the box, object frame (m)")
    handles = [plt.Line2D([], [], color=COLOURS[c], marker="o", ls="", label=f"{c}") for c in ("unguided", "guided")]
    handles.append(plt.Line2D([], [], color="0.3", marker="x", ls="", label="infeasible for the robot"))
    fig.legend(handles=handles, loc="upper right")
    fig.suptitle("Experiment 2: the grasps chosen without and with cues")
    save(fig, out, "fig6_grasps")


def box_edges(centre, R, size):
    """The 12 edges of a box (full extents `size` along R's columns) as pairs of points."""
    h = np.array(size) / 2
    corners = [centre + R @ (h * np.array([sx, sy, sz])) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    pairs = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]
    return [(corners[a], corners[b]) for a, b in pairs]


def mean_grasp(tr, cond):
    """Mean TCP position (object frame) and mean orientation of a condition's admissible grasps."""
    sel = [p for p in tr if p["condition"] == cond and p["admissible"] == "1"]
    if not sel:
        return None, None, 0
    t = np.mean([[num(p["grasp_x_m"]), num(p["grasp_y_m"]), num(p["grasp_z_m"])] for p in sel], axis=0)
    q0 = np.array([num(sel[0][k]) for k in ("grasp_qw", "grasp_qx", "grasp_qy", "grasp_qz")])
    qs = []
    for p in sel:
        q = np.array([num(p[k]) for k in ("grasp_qw", "grasp_qx", "grasp_qy", "grasp_qz")])
        qs.append(q if q @ q0 >= 0 else -q)  # one hemisphere
    q = np.mean(qs, axis=0)
    q /= np.linalg.norm(q)
    return t, quat_to_R(*q), len(sel)


def figure6_paper(out):
    """Fig. 6 as the paper draws it: the object in the robot's workspace with its post-grasp path
    (dotted red) and the mean grasp without (left) and with (right) guidance; one row per path."""
    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the 3-D projection)
    size = (0.20, 0.05, 0.05)
    fig = plt.figure(figsize=(10, 12))
    fig.subplots_adjust(left=0.02, right=0.98, top=0.93, bottom=0.02, wspace=0.02, hspace=0.12)
    for r_i, path in enumerate(PATHS):
        tr = trial_table(out, "exp2", path)
        obj = rows(os.path.join(out, "exp2", path, "path.csv"))
        P = np.array([[num(q["x_m"]), num(q["y_m"]), num(q["z_m"])] for q in obj])
        R0 = quat_to_R(*(num(obj[0][k]) for k in ("qw", "qx", "qy", "qz")))
        R1 = quat_to_R(*(num(obj[-1][k]) for k in ("qw", "qx", "qy", "qz")))
        for c_i, cond in enumerate(("unguided", "guided")):
            ax = fig.add_subplot(3, 2, 2 * r_i + c_i + 1, projection="3d")
            lo = P.min(axis=0) - 0.15
            hi = P.max(axis=0) + 0.15
            # The table top around the scene, and an arrow towards the robot base (the world origin).
            xs, ys = np.meshgrid([lo[0], hi[0]], [lo[1], hi[1]])
            towards = -P[0, :2] / np.linalg.norm(P[0, :2]) * 0.12
            ax.quiver(P[0, 0] - 0.05, P[0, 1], 0, towards[0], towards[1], 0, color="0.3", lw=1.5)
            ax.text(P[0, 0] - 0.05 + towards[0], P[0, 1] + towards[1], 0.01, "to the robot", fontsize=7)
            ax.plot_surface(xs, ys, np.zeros_like(xs), color="#d9c7a7", alpha=0.25, linewidth=0)
            for a, b in box_edges(P[0], R0, size):
                ax.plot(*zip(a, b), color="#1d3557", lw=1.5)
            for a, b in box_edges(P[-1], R1, size):
                ax.plot(*zip(a, b), color="#1d3557", lw=0.8, alpha=0.35)
            ax.plot(P[:, 0], P[:, 1], P[:, 2], ":", color="red", lw=2.5)
            t, R, n = mean_grasp(tr, cond)
            if t is not None:
                w = P[0] + R0 @ t
                approach = R0 @ R[:, 2]
                closing = R0 @ R[:, 1]
                back = w - 0.09 * approach  # the gripper body, behind the TCP
                ax.plot(*zip(back, w), color=COLOURS[cond], lw=3)
                for sgn in (-1, 1):
                    tip = w + sgn * 0.045 * closing
                    ax.plot(*zip(w - 0.02 * approach + sgn * 0.045 * closing, tip + 0.01 * approach),
                            color=COLOURS[cond], lw=2.5)
                ax.scatter(*w, color=COLOURS[cond], s=50, depthshade=False)
                ax.set_title(f"{path}, {'without' if cond == 'unguided' else 'with'} guidance: mean of {n} grasps,\n"
                             f"{100 * t[0]:+.1f} cm along the box, approach "
                             f"{math.degrees(math.acos(max(-1, min(1, -approach[2])))):.0f} deg from vertical",
                             fontsize=8)
            ax.set_xlim(lo[0], hi[0])
            ax.set_ylim(lo[1], hi[1])
            ax.set_zlim(0, 0.35)
            ax.set_box_aspect((hi[0] - lo[0], hi[1] - lo[1], 0.35))
            ax.view_init(elev=25, azim=-120)
            ax.set_xlabel("x (m)", fontsize=7)
            ax.set_ylabel("y (m)", fontsize=7)
            ax.set_zlabel("z (m)", fontsize=7)
            ax.tick_params(labelsize=6)
    fig.suptitle("Fig. 6 as in the paper: the object in the workspace, its post-grasp path (dotted red; faint: "
                 "the object at the end) and the mean grasp without (left) and with (right) guidance", fontsize=10)
    save(fig, out, "fig6_paper")


def reduction_ci(out, sub, path, seed=1, resamples=4000):
    """The H and mean joint speed reductions (percent, as summary.json defines them: 1 - mean guided /
    mean unguided, H over admissible feasible grasps, speed over executed trials) with 95 % bootstrap
    CIs, resampling the virtual people (trial indices, both conditions together)."""
    tr = trial_table(out, sub, path)
    people = sorted({int(p["trial"]) for p in tr})
    slot = {k: i for i, k in enumerate(people)}
    rng = np.random.default_rng(seed)
    samples = rng.integers(0, len(people), size=(resamples, len(people)))  # people drawn, per resample

    def reductions(picks, key, need):
        """1 - mean guided / mean unguided for each row of person indices (NaN where undefined)."""
        means = {}
        for c in ("unguided", "guided"):
            total, count = np.zeros(len(people)), np.zeros(len(people))
            for p in tr:
                if p["condition"] == c and all(p[n] == "1" for n in need):
                    total[slot[int(p["trial"])]] += num(p[key])
                    count[slot[int(p["trial"])]] += 1
            with np.errstate(invalid="ignore", divide="ignore"):
                means[c] = total[picks].sum(axis=1) / count[picks].sum(axis=1)
        with np.errstate(invalid="ignore", divide="ignore"):
            r = 100.0 * (1.0 - means["guided"] / means["unguided"])
        return np.where(np.isfinite(r) & (means["unguided"] > 0), r, np.nan)

    result = {}
    for name, key, need in (("H", "H", ["admissible", "feasible"]), ("speed", "mean_joint_speed_rad_s", ["executed"])):
        point = float(reductions(np.arange(len(people))[None, :], key, need)[0])
        boots = reductions(samples, key, need)
        boots = boots[np.isfinite(boots)]
        lo, hi = (np.percentile(boots, [2.5, 97.5]) if len(boots) > 10 else (math.nan, math.nan))
        result[name] = {"pct": point, "ci95": [float(lo), float(hi)]}
    un = [p for p in tr if p["condition"] == "unguided"]
    ok = [p for p in un if p["admissible"] == "1" and p["feasible"] == "1"]
    sig = [num(p["min_singular_value"]) for p in ok]
    result["unguided_executable"] = {"n": len(ok), "of": len(un),
                                     "sigma_min": [float(np.min(sig)), float(np.median(sig)), float(np.max(sig))]
                                     if sig else None}
    reasons = {}
    for p in un:
        if p not in ok:
            reasons[p["reason"].split(" at ")[0]] = reasons.get(p["reason"].split(" at ")[0], 0) + 1
    result["unguided_not_executable"] = reasons
    g = [p for p in tr if p["condition"] == "guided"]
    result["arrived"] = {c: sum(p["arrived"] == "1" for p in tr if p["condition"] == c) for c in ("unguided", "guided")}
    result["executed"] = {c: sum(p["executed"] == "1" for p in tr if p["condition"] == c) for c in ("unguided", "guided")}
    result["trials"] = {"unguided": len(un), "guided": len(g)}
    return result


def finite(x):
    x = float(x)
    return x if math.isfinite(x) else None


def paired(tr, key, need):
    by = {}
    for p in tr:
        if all(p[k] == "1" for k in need):
            by.setdefault(int(p["trial"]), {})[p["condition"]] = num(p[key])
    pairs = [(v["unguided"], v["guided"]) for v in by.values() if "unguided" in v and "guided" in v]
    return np.array(pairs).reshape(-1, 2)


def study_stats(out):
    result = {}
    for path in PATHS:
        tr = trial_table(out, "study", path)
        entry = {}
        for key, need, name in [("H", ["admissible", "feasible"], "H"),
                                ("mean_joint_speed_rad_s", ["executed"], "mean_joint_speed")]:
            pr = paired(tr, key, need)
            e = {"pairs": int(len(pr))}
            if len(pr) >= 3:
                d = pr[:, 0] - pr[:, 1]
                e["mean_difference"] = float(np.mean(d))
                # None (null in JSON) where a test is undefined, e.g. differences without variance.
                e["paired_t_p"] = finite(sstats.ttest_rel(pr[:, 0], pr[:, 1]).pvalue)
                e["wilcoxon_p"] = finite(sstats.wilcoxon(pr[:, 0], pr[:, 1]).pvalue) if np.any(d != 0) else 1.0
            entry[name] = e
        n_cond = {c: len([p for p in tr if p["condition"] == c]) for c in ("unguided", "guided")}
        feas = {c: len([p for p in tr if p["condition"] == c and p["feasible"] == "1" and p["admissible"] == "1"])
                for c in ("unguided", "guided")}
        entry["trials"] = n_cond
        entry["feasible"] = feas
        # Feasibility: exact (Fisher) test of guided against unguided.
        table = [[feas["guided"], n_cond["guided"] - feas["guided"]], [feas["unguided"], n_cond["unguided"] - feas["unguided"]]]
        entry["feasibility_fisher_p"] = float(sstats.fisher_exact(table)[1])
        result[path] = entry
    return result


def fmt(v, digits=1):
    return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def spelled(n):
    """A small count in words, as the report's prose writes it."""
    return NUMBER_WORDS[n] if 0 <= n < len(NUMBER_WORDS) else str(n)


def paper(s):
    """The paper's experiment 2 per path, as tovsim writes it into summary.json (exp2.<path>.paper):
    the H and mean joint speed reductions, the trials per condition, a note where it gives no number."""
    return {path: s["exp2"][path]["paper"] for path in PATHS}


def paper_numbers(p, note_each=False):
    """'H / joint speed' of the paper's reductions on one path, or its note in their place (once, or
    for each of the two with `note_each`)."""
    if "note" in p:
        return f"{p['note']} / {p['note']}" if note_each else p["note"]
    return f"{p['H_reduction_pct']} / {p['jointvel_reduction_pct']}"


def study_against_paper(out, s):
    """The larger study's reductions with 95 % CIs against the paper and the best achievable."""
    L = ["### The study against the paper\n",
         "| path | H reduction % (95 % CI) | mean joint speed reduction % (95 % CI) | paper | best achievable (H / joint speed) | unguided grasps executable | their sigma_min (min / median / max) | executions arrived (unguided / guided) |",
         "|---|---|---|---|---|---|---|---|"]
    cis = {}
    for path in PATHS:
        r = reduction_ci(out, "study", path)
        cis[path] = r
        o = s.get("optimum", {}).get(path)
        best = f"{fmt(o['reduction_H_pct'])} / {fmt(o['reduction_jvi_pct'])}" if o else "n/a"
        theirs = paper_numbers(paper(s)[path], note_each=True)
        ue = r["unguided_executable"]
        sig = "n/a" if ue["sigma_min"] is None else " / ".join(f"{v:.3f}" for v in ue["sigma_min"])
        L.append(f"| {path} | {fmt(r['H']['pct'])} ({fmt(r['H']['ci95'][0])} to {fmt(r['H']['ci95'][1])}) | "
                 f"{fmt(r['speed']['pct'])} ({fmt(r['speed']['ci95'][0])} to {fmt(r['speed']['ci95'][1])}) | {theirs} | "
                 f"{best} | {ue['n']}/{ue['of']} | {sig} | {r['arrived']['unguided']}/{r['executed']['unguided']} / "
                 f"{r['arrived']['guided']}/{r['executed']['guided']} |")
    L.append("\nCIs: percentile bootstrap over the virtual people (4000 resamples, both conditions of a person "
             "together). Unguided grasps not executable on T2: " +
             (", ".join(f"{n} {k}" for k, n in sorted(cis["T2"]["unguided_not_executable"].items())) or "none") + ".\n")
    with open(os.path.join(out, "study_reductions.json.tmp"), "w") as f:
        json.dump(cis, f, indent=2)
    os.replace(os.path.join(out, "study_reductions.json.tmp"), os.path.join(out, "study_reductions.json"))
    L.extend(differences(s, cis))
    return L


def differences(s, cis):
    """Why the study's numbers differ from the paper's, with the numbers of this run."""
    o = s.get("optimum", {})
    if not all(o.get(p) for p in PATHS):
        return []
    theirs = paper(s)

    def share(path, key):
        best = o[path]["reduction_H_pct" if key == "H" else "reduction_jvi_pct"]
        got = cis[path][key]["pct"]
        return f"{got:.1f} % of a possible {best:.1f} %"
    t2 = cis["T2"]["unguided_executable"]
    g = o["T2"]["grasp"]
    tilt = math.degrees(math.acos(max(-1.0, min(1.0, -quat_to_R(*g[3:])[2, 2]))))
    return [
        "**The differences, explained.**\n",
        f"- *T1* (paper {paper_numbers(theirs['T1'])}): the virtual people cut H by {share('T1', 'H')} and the "
        f"joint speed by {share('T1', 'speed')} (*best achievable*: the admissible optimum). "
        + (f"No admissible grasp reaches the paper's {theirs['T1']['H_reduction_pct']} % on T1 here (at most "
           f"{o['T1']['reduction_H_pct']:.1f} %): "
           "T1's potential falls towards the far edge of the reach, where T3's is smallest, and the score trades "
           "the two (maps). " if o["T1"]["reduction_H_pct"] < theirs["T1"]["H_reduction_pct"] else "") +
        "The "
        "joint-speed reduction is smaller than the H reduction for the optimum itself: H weighs the "
        "ellipsoid radius squared, the joint speed only its square root.",
        f"- *T2* (paper {paper_numbers(theirs['T2'])}): {t2['n']} of {t2['of']} unguided grasps are executable, "
        f"none of them with sigma_min above {t2['sigma_min'][2]:.3f} along its path (median {t2['sigma_min'][1]:.3f}; the others: "
        + (", ".join(f"{n} {k}" for k, n in sorted(cis["T2"]["unguided_not_executable"].items())) or "none") +
        "): the paper's 'always passing very "
        f"close to a kinematic singularity'. The optimum removes {o['T2']['reduction_H_pct']:.1f} % of H (the paper's "
        f"people {theirs['T2']['H_reduction_pct']} %), but the virtual people reach {share('T2', 'H')}, and for the "
        f"joint speed {share('T2', 'speed')}: the optimum tilts the approach by {tilt:.0f} deg from vertical, "
        "while the cue's torque (cue_gains.rotation) moves the noise-modelled person's hand by a few degrees "
        "only; the translational cue takes the grasp to the 5 cm centre-offset limit instead (Fig. 6). "
        "How readily the person yields is not what holds T2 back: the sensitivity study "
        "(scripts/sensitivity.sh, in the README) makes the person yield up to four times as fast to the torque, "
        "and T2's reduction barely moves while T3's grows away from the paper's none. The paper's people chose "
        "grasps that this model's admissible set, or this scene, does not offer.",
        f"- *T3* (paper {paper_numbers(theirs['T3'])}): H falls by {share('T3', 'H')}. The paper's 'no significant "
        f"effect' came from {spelled(theirs['T3']['trials'])} trials per condition; with 100 paired virtual people a "
        "reduction of this size is highly significant. The "
        "criterion's T3 bound (at most 5 % to gain) holds nowhere where the intuitive grasp can follow all "
        "three paths: the admissible optimum always finds a grasp at least this much cheaper on T3 "
        "(the T3 map); it is smallest near the far edge of the reach, where T1's potential runs out and the box's far "
        "end goes out of reach, so the score trades T3's shortfall against T1's.",
        "- *Executed paths*: the cues also turn the gripper about its approach (guided grasps end up to 12 deg off "
        "in yaw, within the 15 deg closing-axis tolerance), and closing re-seats the box against the pads by "
        "that much; the arrival check allows 20 deg for that reason (exp2_T*.yaml). The joint speeds are "
        "measured in MuJoCo either way.\n",
    ]


def scene_section(out, s):
    """The section 'Identifying the paper's scene' from the sweeps in DIR/sweep/."""
    coarse, zoom = os.path.join(out, "sweep", "coarse"), os.path.join(out, "sweep", "zoom")
    if not os.path.exists(os.path.join(zoom, "identify.json")):
        return []
    with open(os.path.join(coarse, "identify.json")) as f:
        ic = json.load(f)
    with open(os.path.join(zoom, "identify.json")) as f:
        iz = json.load(f)
    sw = s["sweep"]
    ch = iz["chosen"]
    L = ["## Identifying the paper's scene\n",
         "The paper gives the three object paths in the robot base frame but neither where the object stands nor "
         "the sign of T2's rotation. Both were identified by a placement sweep (`tovsim sweep`: per placement the "
         "intuitive grasp's H, joint-velocity integral, sigma_min and feasibility, and the admissible optimum) "
         f"over x = {sw['coarse']['x']}, y = {sw['coarse']['y']} (m, lo:hi:n, box along x), then a zoom "
         f"x = {sw['zoom']['x']}, y = {sw['zoom']['y']} around the best placement, with T2 turning by +90 and by "
         "-90 deg. The IK branch at every placement is the hand-picked scene's (robot.seed_q_deg) carried over by IK "
         "continuation in 1 cm steps, the arm holding the intuitive grasp.\n",
         "**Criterion** (renders/plot_sweep.py, `CRITERION`): " + iz["criterion_text"] + "\n",
         f"**Chosen scene:** the box at ({ch['x']:.2f}, {ch['y']:.2f}) m, T2 turning by "
         f"{ch['T2'][2:]} deg: score {ch['score']:.3f}; there T2's intuitive grasp passes at sigma_min "
         f"{ch['sigma']:.3f}, and the best achievable H reductions are T1 {ch['r1']:.1f} %, T2 {ch['r2']:.1f} %, "
         f"T3 {ch['r3']:.1f} %. The exp2 scenarios stand at ({sw['scenario_placement'][0]:.2f}, "
         f"{sw['scenario_placement'][1]:.2f}).\n"]
    if not iz["all_hold_somewhere"] and not ic["all_hold_somewhere"]:
        broken = [k for k, v in ic["held_anywhere"].items() if not (v or iz["held_anywhere"][k])]
        L.append("**No placement satisfies all observations.** " +
                 ("Nowhere where the intuitive grasp follows all three paths is the T3 bound met: the best achievable "
                  f"T3 reduction is at least {ic['min_T3_reduction_executable']:.1f} % over the coarse grid "
                  f"(T3 map: no white 5 % contour) and {iz['min_T3_reduction_executable']:.1f} % over the zoom. "
                  if "T3_reduction" in broken else "") +
                 "The observations also pull apart: T1's 30-60 % holds nearer the robot, T2's singular passage "
                 "needs -90 deg and y below about -0.2 m or above 0, and the T3 reduction is lowest at the far "
                 "edge of the reach, where T1's falls under 30 % and the box's far end goes out of reach ('e' on "
                 "the maps). The chosen scene is the best compromise the score finds (score map).\n")
    L.append("| x | y | T2 | score | T2 sigma_min | T1 best % | T2 best % | T3 best % |")
    L.append("|---|---|---|---|---|---|---|---|")
    with open(os.path.join(zoom, "identify.csv")) as f:
        top = [e for e in csv.DictReader(f) if e["score"]][:10]
    for e in top:
        L.append(f"| {float(e['x']):.2f} | {float(e['y']):.2f} | {e['T2']} | {float(e['score']):.3f} | "
                 f"{float(e['sigma']):.3f} | {float(e['r1']):.1f} | {float(e['r2']):.1f} | {float(e['r3']):.1f} |")
    L.append("\n(the ten best placements of the zoom; all in `sweep/zoom/identify.csv`)\n")
    L.append("The five best of the coarse sweep (`sweep/coarse/identify.csv`): the criterion is nearly flat along a "
             "ridge where T1's shortfall and T3's trade against each other, so the runner-up can lie far away.\n")
    L.append("| x | y | T2 | score | T2 sigma_min | T1 best % | T2 best % | T3 best % |")
    L.append("|---|---|---|---|---|---|---|---|")
    with open(os.path.join(coarse, "identify.csv")) as f:
        for e in [e for e in csv.DictReader(f) if e["score"]][:5]:
            L.append(f"| {float(e['x']):.2f} | {float(e['y']):.2f} | {e['T2']} | {float(e['score']):.3f} | "
                     f"{float(e['sigma']):.3f} | {float(e['r1']):.1f} | {float(e['r2']):.1f} | {float(e['r3']):.1f} |")
    L.append("")
    L.append("Maps of the coarse sweep, per path: left the best achievable H reduction, right the intuitive grasp's "
             "sigma_min; letters where the intuitive grasp cannot follow the path; white contours the criterion's "
             "bounds on that path (cyan: sigma_min = 0.05); the star the exp2 scenarios' placement (the chosen scene), the "
             "square the hand-picked one.\n")
    for path in ("T1", "T2p90", "T2m90", "T3"):
        L.append(f"![sweep {path}](sweep/coarse/figures/sweep_{path}.png)\n")
    L.append("The criterion's score, coarse sweep and zoom:\n")
    L.append("![score, coarse](sweep/coarse/figures/sweep_score.png)\n")
    L.append("![score, zoom](sweep/zoom/figures/sweep_score.png)\n")
    return L


def panda_section(s):
    """The larger study on both robots: the Viper against the Panda, the same virtual people."""
    L = [f"## Beyond the paper: the Viper against a redundant arm (Franka Emika Panda), "
         f"{s['settings']['study_trials']} virtual operators per path and condition\n"]
    L.append("The Panda (7 joints) runs under the redundancy resolution of docs/redundant_tov.md (minimum-norm "
             "velocity IK plus a null-space joint-centering term), in its own scene identified by the same placement "
             "sweep (scenarios/bases/panda_exp2.yaml); the people, paths and cues are the Viper's study's. Means over "
             "the admissible feasible grasps (H, the TOV's joint-velocity integral) and over the executed trials "
             "(mean joint speed); reductions 1 - guided / unguided.\n")
    L.append("| path | robot | H unguided | H guided | H reduction % | joint-velocity integral unguided (rad) | guided | "
             "reduction % | mean joint speed reduction % | feasible unguided / guided |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")

    def mean(c, cond, key):
        x = c[cond][key]
        return x["mean"] if x["n"] > 0 else None

    for path in PATHS:
        for robot, sub in (("Viper s850", "study"), ("Panda", "panda_study")):
            e = s[sub][path]
            c = e["conditions"]
            ju, jg = mean(c, "unguided", "joint_velocity_integral"), mean(c, "guided", "joint_velocity_integral")
            jr = 100.0 * (1.0 - jg / ju) if ju and jg is not None else None
            hu, hg = mean(c, "unguided", "H"), mean(c, "guided", "H")
            L.append(f"| {path} | {robot} | {fmt(hu, 3)} | {fmt(hg, 3)} | {fmt(e.get('H_reduction_pct'))} | "
                     f"{fmt(ju, 3)} | {fmt(jg, 3)} | {fmt(jr)} | {fmt(e.get('jointvel_reduction_pct'))} | "
                     f"{c['unguided']['feasible']}/{c['unguided']['trials']} / "
                     f"{c['guided']['feasible']}/{c['guided']['trials']} |")
    L.append("")
    return L


def report(out, summary, st, fig3):
    s = summary
    L = []
    L.append("# tovsim reproduce: Ghalamzan et al., IROS 2017\n")
    L.append(f"Settings: {s['settings']['trials']} trials per path and condition for experiment 2 (the paper's "
             f"{spelled(paper(s)['T1']['trials'])}), "
             f"{s['settings']['study_trials']} virtual operators per path and condition for the larger study, seed "
             f"{s['settings']['seed']}. Every number below is in `summary.json`, `stats.json` and the CSV files.\n")
    L.append("## Experiment 2: guided against unguided grasping\n")
    L.append("| path | H reduction % | mean joint speed reduction % | paper's numbers (H / joint speed) | best achievable (H / joint-velocity integral) | feasible grasps (unguided / guided) |")
    L.append("|---|---|---|---|---|---|")
    for path in PATHS:
        e = s["exp2"][path]
        c = e["conditions"]
        o = s.get("optimum", {}).get(path)
        best = f"{fmt(o['reduction_H_pct'])} / {fmt(o['reduction_jvi_pct'])}" if o else "n/a"
        L.append(f"| {path} | {fmt(e.get('H_reduction_pct'))} | {fmt(e.get('jointvel_reduction_pct'))} | "
                 f"{paper_numbers(e['paper'])} | "
                 f"{best} | "
                 f"{c['unguided']['feasible']}/{c['unguided']['trials']} / {c['guided']['feasible']}/{c['guided']['trials']} |")
    L.append("\n*Best achievable*: the admissible optimum of `tovsim optimize` (projected gradient from the intuitive "
             "grasp and a spread of nine starts, hard joint limits) against the intuitive grasp, i.e. what a perfect "
             "guided operator could reach; its joint-velocity integral is the predicted joint speed times the fixed "
             "duration, so its reduction compares with the measured mean joint speed's.")
    L.append("\nH is the chosen grasp's TOV over the whole path (hard joint limits, 100 samples), averaged over the "
             "admissible, feasible grasps; the joint speed is measured in MuJoCo while the robot executes the path "
             "with that grasp. A grasp the robot cannot execute (its path leaves a joint's range, meets a singularity "
             "or leaves the reach) has no H: each mean covers the executable grasps (the last column counts them).\n")
    L.append("![Fig. 5](figures/fig5_exp2.png)\n")
    L.append("![Fig. 6](figures/fig6_grasps.png)\n")
    L.append("Fig. 6 as the paper draws it: the object in the workspace, its post-grasp path and the mean grasp "
             "without and with guidance (experiment 2's trials).\n")
    L.append("![Fig. 6, the paper's view](figures/fig6_paper.png)\n")
    L.append(f"## The larger study: {s['settings']['study_trials']} virtual operators per path and condition\n")
    L.append("| path | H unguided (mean +- 95% CI, n) | H guided | paired t p | Wilcoxon p | joint speed unguided (rad/s) | guided | paired t p | feasible unguided / guided | Fisher p |")
    L.append("|---|---|---|---|---|---|---|---|---|---|")
    for path in PATHS:
        c = s["study"][path]["conditions"]
        h_u, h_g = c["unguided"]["H"], c["guided"]["H"]
        v_u, v_g = c["unguided"]["mean_joint_speed"], c["guided"]["mean_joint_speed"]
        t = st[path]

        def ci(x, d=3):
            return "n/a" if x["n"] == 0 else f"{x['mean']:.{d}f} +- {x['ci95'] if x['ci95'] is not None else 0:.{d}f} ({x['n']})"

        def p(e, k):
            return f"{e[k]:.2g}" if e.get(k) is not None else "n/a"
        L.append(f"| {path} | {ci(h_u)} | {ci(h_g)} | {p(t['H'], 'paired_t_p')} | {p(t['H'], 'wilcoxon_p')} | "
                 f"{ci(v_u)} | {ci(v_g)} | {p(t['mean_joint_speed'], 'paired_t_p')} | "
                 f"{t['feasible']['unguided']}/{t['trials']['unguided']} / {t['feasible']['guided']}/{t['trials']['guided']} | "
                 f"{t['feasibility_fisher_p']:.2g} |")
    L.append("\nPairs: both conditions of one trial index are the same virtual person (intended grasp, noise), so "
             "the tests are paired, over the trials where both grasps are admissible and feasible (H) or executed "
             "(joint speed).\n")
    L.extend(study_against_paper(out, s))
    L.extend(scene_section(out, s))
    if "panda_study" in s:
        L.extend(panda_section(s))
    e1 = s["exp1"]
    L.append("## Experiment 1: passively following the cues\n")
    L.append(f"From a poor start near the object (T1), H falls from {e1['H_start']:.3f} to {e1['H_end']:.3f} and the "
             f"joint-velocity integral from {e1['joint_velocity_integral_start']:.3f} to "
             f"{e1['joint_velocity_integral_end']:.3f} rad in {e1['duration_s']:.1f} s.\n")
    L.append("![Fig. 4](figures/fig4_exp1.png)\n")
    ab = e1["ablation"]
    L.append("## Beyond the paper: the exact gradient against eq. (16)\n")
    L.append(f"Along the experiment-1 run the two gradients differ by {ab['angle_deg_mean']:.1f} deg on average "
             f"(at most {ab['angle_deg_max']:.1f} deg). Following each cue for the same time ends at H = "
             f"{ab['H_end_exact']:.4f} (exact) and {ab['H_end_paper']:.4f} (eq. 16).\n")
    L.append("![ablation](figures/ablation_gradient.png)\n")
    if "cues" in s:
        L.extend(plot_cues.section(s))
    L.append("## Figs. 2 and 3: the 2-link arm\n")
    L.append("![Fig. 2](figures/fig2_planar_line.png)\n")
    L.append(f"On the half circle the best mean TOV radius is at x = {fig3['argmax_mean_radius_x']:.3f} m along the "
             f"top edge and the smallest joint-velocity integral at x = {fig3['argmin_joint_velocity_integral_x']:.3f} m.\n")
    L.append("![Fig. 3](figures/fig3_planar_arc.png)\n")
    L.append("## The intuitive grasp, executed by the robot alone\n")
    L.append("| path | TOV feasible | H | joint-velocity integral (rad) | executed: arrived | measured mean joint speed (rad/s) | core's prediction |")
    L.append("|---|---|---|---|---|---|---|")
    for path in PATHS:
        i, x = s["intuitive"][path], s["execution"][path]
        L.append(f"| {path} | {i['feasible'] and 'yes' or i['reason']} | {fmt(i['H'], 3) if i['H'] is not None else 'n/a'} | "
                 f"{fmt(i['joint_velocity_integral'], 3) if i['joint_velocity_integral'] is not None else 'n/a'} | "
                 f"{'yes' if x['arrived'] else x['reason']} | {x['mean_joint_speed']:.4f} | {x['predicted_mean_joint_speed']:.4f} |")
    L.append("")
    with open(os.path.join(out, "report.md.tmp"), "w") as f:
        f.write("\n".join(L) + "\n")
    os.replace(os.path.join(out, "report.md.tmp"), os.path.join(out, "report.md"))


def sweep_maps(out, summary):
    sw = summary.get("sweep", {})
    for sub in ("coarse", "zoom"):
        d = os.path.join(out, "sweep", sub)
        if os.path.exists(os.path.join(d, "sweep.csv")):
            sw_rows = plot_sweep.load(d)
            ranked = plot_sweep.identify(sw_rows)
            plot_sweep.write_identify(d, ranked)
            plot_sweep.heat_maps(d, sw_rows, ranked, sw.get("handpicked_placement"), sw.get("scenario_placement"),
                                 sw.get("scenario_T2"))


def cue_figure(out, summary):
    if "cues" in summary:
        plot_cues.figure(summary, lambda fig, name: save(fig, out, name))


def stats_and_report(out, summary):
    st = study_stats(out)
    fig3 = fig3_optima(out)
    st["fig3"] = fig3
    with open(os.path.join(out, "stats.json.tmp"), "w") as f:
        json.dump(st, f, indent=2, sort_keys=True)
    os.replace(os.path.join(out, "stats.json.tmp"), os.path.join(out, "stats.json"))
    report(out, summary, st, fig3)


def files_only(draw):
    return lambda out, summary: draw(out)


# The steps of each part. The studies part is two groups of about equal time (one process each).
PARTS = {
    "scene": [[files_only(figure2), files_only(figure3), files_only(figure4), files_only(ablation), sweep_maps]],
    "studies": [[files_only(figure6), files_only(figure5)],
                [files_only(figure6_paper), cue_figure, stats_and_report]],
}


def run_groups(groups, out, summary, jobs):
    """The groups in order with one process, or each in its own forked process (after the imports)."""
    if jobs < 2:
        for group in groups:
            for step in group:
                step(out, summary)
        return
    children = []
    for group in groups[1:]:
        pid = os.fork()
        if pid == 0:
            code = 0
            try:
                for step in group:
                    step(out, summary)
            except SystemExit as e:
                print(e, file=sys.stderr)
                code = 1
            except BaseException:
                traceback.print_exc()
                code = 1
            sys.stderr.flush()
            os._exit(code)
        children.append(pid)
    for step in groups[0]:
        step(out, summary)
    if any(os.waitpid(pid, 0)[1] != 0 for pid in children):
        raise SystemExit("figures: a drawing process failed")


def main():
    parser = argparse.ArgumentParser(description="figures, stats.json and report.md of tovsim reproduce")
    parser.add_argument("dir")
    parser.add_argument("--part", choices=sorted(PARTS), help="one part (default: both, scene first)")
    parser.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1), help="processes for a part's groups")
    parser.add_argument("--summary", help="the summary to read (default: DIR/summary.json)")
    parser.add_argument("--staged", action="store_true", help="the scene part on a line 'scene' on stdin, then the studies part on 'studies'")
    args = parser.parse_args()

    def summary(path=None):
        with open(path or os.path.join(args.dir, "summary.json")) as f:
            return json.load(f)

    if args.staged:
        # tovsim stops this process (end of input, SIGTERM) when it stops: a Ctrl-C on the terminal
        # is its to handle, not a traceback here.
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        if sys.stdin.readline().strip() != "scene":
            return 3
        run_groups(PARTS["scene"], args.dir, summary(args.summary), 1)
        sys.stdout.flush()
        if sys.stdin.readline().strip() != "studies":
            return 3
        run_groups(PARTS["studies"], args.dir, summary(), args.jobs)
        return 0
    for part in [args.part] if args.part else ["scene", "studies"]:
        run_groups(PARTS[part], args.dir, summary(args.summary), args.jobs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
