"""The placement sweep (tovsim sweep): the paper's scene identified, and one heat map per path.

    python3 renders/plot_sweep.py SWEEP_DIR [--today X,Y]

reads SWEEP_DIR/sweep.csv and writes SWEEP_DIR/identify.csv (the criterion's score of every
placement and T2 sign), SWEEP_DIR/identify.json (the chosen scene) and SWEEP_DIR/figures/
(sweep_<path>.png per path, sweep_score.png). The criterion turns the paper's three observations
(section VI-B) into numbers; CRITERION below is its single statement.
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The paper's observations as bounds on the sweep's quantities (reduction: the admissible optimum's
# H reduction against the intuitive grasp, percent; sigma_min: the intuitive grasp's path).
CRITERION = {
    "T2_sigma_max": 0.05,       # T2 intuitive: executable, yet "very close to a singularity" (near_singular_threshold)
    "T2_reduction_min": 80.0,   # T2: the cues cut H by 87 %: the best achievable must be at least 80 %
    "T1_reduction_range": (30.0, 60.0),  # T1: cut by 40 %: the best achievable between 30 and 60 %
    "T3_reduction_max": 5.0,    # T3: "already optimal": at most 5 % to gain
}
CRITERION_TEXT = (
    "A placement (x, y) and a sign of T2's rotation qualify when (1) the intuitive grasp is admissible and "
    "executable (TOV-feasible with hard joint limits) on T1, T2 and T3, and the box can be grasped anywhere along "
    "it (the grasp at -5, -2.5, +2.5 and +5 cm along the box, top-down and tilted by +-10 deg about the closing "
    "axis, reachable with sigma_min above the singular threshold: the paper's people chose their grasp position "
    "freely); (2) on T2 its path's sigma_min is below "
    "near_singular_threshold = 0.05 (the paper: 'always passing very close to a kinematic singularity'); (3) the "
    "best achievable H reduction (the admissible optimum of `tovsim optimize` against the intuitive grasp) is at "
    "least 80 % on T2, (4) between 30 and 60 % on T1 and (5) at most 5 % on T3. Score = the sum of the shortfalls, "
    "each in its natural unit: sigma_min / 0.05 - 1 for (2), percentage points / 100 for (3)-(5); 0 means all "
    "hold; placements failing (1) are not scored. The lowest score wins (ties: the larger T2 reduction).")


def load(sweep_dir):
    with open(os.path.join(sweep_dir, "sweep.csv")) as f:
        return list(csv.DictReader(f))


def fnum(v):
    return float(v) if v not in ("", None) else math.nan


def executable(r):
    return r["intuitive_admissible"] == "1" and r["intuitive_feasible"] == "1"


def graspable_along(r):
    return r.get("graspable_along", "1") == "1"


def optimum_computed(r):
    """False where `tovsim sweep --optimum needed|none` did not search (its optimum cells empty)."""
    return r.get("optimum_found", "0") != ""


def shortfalls(t1, t2, t3):
    """Per-observation shortfall of one placement (0 = holds), or None if (1) fails."""
    if not all(r is not None and executable(r) and graspable_along(r) for r in (t1, t2, t3)):
        return None
    c = CRITERION
    r1, r2, r3 = (fnum(r["reduction_H_pct"]) for r in (t1, t2, t3))
    sigma = fnum(t2["intuitive_sigma_min"])
    if any(math.isnan(v) for v in (r1, r2, r3, sigma)):
        return None
    lo, hi = c["T1_reduction_range"]
    return {
        "T2_singular": max(0.0, sigma / c["T2_sigma_max"] - 1.0),
        "T2_reduction": max(0.0, c["T2_reduction_min"] - r2) / 100.0,
        "T1_reduction": max(0.0, lo - r1, r1 - hi) / 100.0,
        "T3_reduction": max(0.0, r3 - c["T3_reduction_max"]) / 100.0,
        "r1": r1, "r2": r2, "r3": r3, "sigma": sigma,
    }


def identify(rows):
    """The score of every placement (x, y, yaw) and T2 sign; the best first."""
    by = {}
    for r in rows:
        by[(r["path"], float(r["x"]), float(r["y"]), float(r["yaw_deg"]))] = r
    places = sorted({(float(r["x"]), float(r["y"]), float(r["yaw_deg"])) for r in rows})
    t2_labels = sorted({r["path"] for r in rows if r["path"].startswith("T2")})
    out = []
    for (x, y, yaw) in places:
        for t2 in t2_labels:
            s = shortfalls(by.get(("T1", x, y, yaw)), by.get((t2, x, y, yaw)), by.get(("T3", x, y, yaw)))
            entry = {"x": x, "y": y, "yaw_deg": yaw, "T2": t2}
            if s is None:
                entry["score"] = math.inf
            else:
                entry.update(s)
                entry["score"] = s["T2_singular"] + s["T2_reduction"] + s["T1_reduction"] + s["T3_reduction"]
            out.append(entry)
    out.sort(key=lambda e: (e["score"], -e.get("r2", 0.0)))
    return out


def write_identify(sweep_dir, ranked):
    keys = ["x", "y", "yaw_deg", "T2", "score", "T2_singular", "T2_reduction", "T1_reduction", "T3_reduction",
            "sigma", "r1", "r2", "r3"]
    with open(os.path.join(sweep_dir, "identify.csv.tmp"), "w") as f:
        f.write(",".join(keys) + "\n")
        for e in ranked:
            f.write(",".join("" if (k not in e or (isinstance(e[k], float) and not math.isfinite(e[k])))
                             else str(e[k]) for k in keys) + "\n")
    os.replace(os.path.join(sweep_dir, "identify.csv.tmp"), os.path.join(sweep_dir, "identify.csv"))
    best = ranked[0]
    held = {k: best.get(k, math.inf) == 0.0 for k in ("T2_singular", "T2_reduction", "T1_reduction", "T3_reduction")}
    # Which observations hold anywhere (each alone) among the executable placements.
    scored = [e for e in ranked if math.isfinite(e["score"])]
    anywhere = {k: any(e[k] == 0.0 for e in scored) for k in held}
    doc = {"criterion": CRITERION, "criterion_text": CRITERION_TEXT, "chosen": best, "held_at_chosen": held,
           "held_anywhere": anywhere, "scored_placements": len(scored),
           "all_hold_somewhere": any(e["score"] == 0.0 for e in scored),
           "min_T3_reduction_executable": min((e["r3"] for e in scored), default=None)}
    with open(os.path.join(sweep_dir, "identify.json.tmp"), "w") as f:
        json.dump(doc, f, indent=2)
    os.replace(os.path.join(sweep_dir, "identify.json.tmp"), os.path.join(sweep_dir, "identify.json"))
    return doc


def grid(rows, path, key, yaw):
    sel = [r for r in rows if r["path"] == path and float(r["yaw_deg"]) == yaw]
    xs = sorted({float(r["x"]) for r in sel})
    ys = sorted({float(r["y"]) for r in sel})
    Z = np.full((len(ys), len(xs)), np.nan)
    reasons = {}
    for r in sel:
        i, j = ys.index(float(r["y"])), xs.index(float(r["x"]))
        if executable(r):
            Z[i, j] = fnum(r[key])
            if not graspable_along(r):
                reasons[(i, j)] = "along"
            elif not optimum_computed(r):
                reasons[(i, j)] = "not_computed"
        else:
            reasons[(i, j)] = r["intuitive_reason"] if r["intuitive_admissible"] == "1" else "inadmissible"
    return np.array(xs), np.array(ys), Z, reasons


REASON_MARK = {"joint_limit": "J", "singular": "S", "ik_failed": "R", "ik_branch_jump": "B", "no_ik_seed": "R",
               "inadmissible": "A", "along": "e", "not_computed": "-"}
# Marks of the optimum's panel only (the intuitive grasp's sigma_min is there).
OPTIMUM_ONLY = {"not_computed"}


def edges(v):
    d = (v[1] - v[0]) if len(v) > 1 else 0.02
    return np.concatenate([v - d / 2, [v[-1] + d / 2]])


def mark(ax, chosen, today):
    if today:
        ax.plot(*today, marker="s", ms=11, mfc="none", mec="white", mew=2, label="hand-picked placement")
    if chosen:
        ax.plot(chosen[0], chosen[1], marker="*", ms=16, mfc="gold", mec="black", label="chosen scene")


def heat_maps(sweep_dir, rows, ranked, today=None, chosen=None, chosen_t2=None):
    """One PNG per path and the score map; the star at `chosen` (x, y) with T2 sign `chosen_t2`
    (default: this sweep's best), the square at `today` (the hand-picked placement)."""
    figdir = os.path.join(sweep_dir, "figures")
    os.makedirs(figdir, exist_ok=True)
    yaw = sorted({float(r["yaw_deg"]) for r in rows})[0]
    best = ranked[0] if ranked and math.isfinite(ranked[0]["score"]) else None
    if chosen is None and best:
        chosen, chosen_t2 = (best["x"], best["y"]), best["T2"]
    best = {"T2": chosen_t2} if chosen else None
    c = CRITERION
    written = []
    for path in sorted({r["path"] for r in rows}):
        fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
        xs, ys, Z, reasons = grid(rows, path, "reduction_H_pct", yaw)
        _, _, S, _ = grid(rows, path, "intuitive_sigma_min", yaw)
        for ax, data, title, cmap, vmin, vmax in (
                (axes[0], Z, "best achievable H reduction (%)", "viridis", 0, 100),
                (axes[1], S, "intuitive grasp: sigma_min along the path", "magma", 0.0, 0.15)):
            m = ax.pcolormesh(edges(xs), edges(ys), np.ma.masked_invalid(data), cmap=cmap, vmin=vmin, vmax=vmax,
                              shading="flat")
            fig.colorbar(m, ax=ax)
            for (i, j), why in reasons.items():
                if ax is axes[0] or why not in OPTIMUM_ONLY:
                    ax.text(xs[j], ys[i], REASON_MARK.get(why, "?"), ha="center", va="center", fontsize=8,
                            color="0.35")
            ax.set_facecolor("0.88")
            ax.set_xlabel("object x (m, robot base frame)")
            ax.set_ylabel("object y (m)")
            ax.set_title(title, fontsize=10)
            ax.set_aspect("equal")
            mark(ax, chosen if (best and (path == best["T2"] or not path.startswith("T2"))) else None, today)
        # The criterion's own bound on this path, as a contour.
        X, Y = np.meshgrid(xs, ys)
        if path.startswith("T2"):
            levels, ax_sigma = [c["T2_reduction_min"]], axes[1]
            if np.isfinite(S).sum() > 3 and np.nanmin(S) < c["T2_sigma_max"] < np.nanmax(S):
                ax_sigma.contour(X, Y, np.ma.masked_invalid(S), levels=[c["T2_sigma_max"]], colors="cyan",
                                 linewidths=1.5)
        elif path == "T1":
            levels = list(c["T1_reduction_range"])
        else:
            levels = [c["T3_reduction_max"]]
        if np.isfinite(Z).sum() > 3 and np.nanmin(Z) < max(levels) and np.nanmax(Z) > min(levels):
            axes[0].contour(X, Y, np.ma.masked_invalid(Z), levels=levels, colors="white", linewidths=1.5)
        fig.suptitle(f"Path {path} (object yaw {yaw:g} deg). Letters: the intuitive grasp is not executable (J joint "
                     "limit, S singular, R out of reach, B branch jump, A inadmissible),\nor it is but part of the box "
                     "is out of reach (e); a dash: its optimum was not computed (--optimum needed: another path is "
                     "not executable there)", fontsize=9)
        handles, labels = axes[0].get_legend_handles_labels()
        if handles:
            axes[0].legend(handles, labels, fontsize=7, loc="lower left")
        fig.tight_layout()
        name = f"sweep_{path.replace('+', 'p').replace('-', 'm')}"
        fig.savefig(os.path.join(figdir, name + ".png"), dpi=110)
        plt.close(fig)
        written.append(name)
    # The score per placement, one panel per T2 sign.
    t2s = sorted({e["T2"] for e in ranked})
    fig, axes = plt.subplots(1, len(t2s), figsize=(6 * len(t2s), 4.8), squeeze=False)
    for ax, t2 in zip(axes[0], t2s):
        sel = [e for e in ranked if e["T2"] == t2 and e["yaw_deg"] == yaw]
        xs = np.array(sorted({e["x"] for e in sel}))
        ys = np.array(sorted({e["y"] for e in sel}))
        Z = np.full((len(ys), len(xs)), np.nan)
        for e in sel:
            if math.isfinite(e["score"]):
                Z[list(ys).index(e["y"]), list(xs).index(e["x"])] = e["score"]
        m = ax.pcolormesh(edges(xs), edges(ys), np.ma.masked_invalid(Z), cmap="RdYlGn_r", vmin=0, vmax=1.0)
        fig.colorbar(m, ax=ax, label="score (0: every observation holds)")
        for e in sel:
            if math.isfinite(e["score"]):
                ax.text(e["x"], e["y"], f"{e['score']:.2f}", ha="center", va="center", fontsize=6)
        ax.set_facecolor("0.88")
        ax.set_title(f"criterion score with {t2} (grey: fails condition 1)", fontsize=9)
        ax.set_xlabel("object x (m)")
        ax.set_ylabel("object y (m)")
        ax.set_aspect("equal")
        mark(ax, chosen if best and best["T2"] == t2 else None, today)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "sweep_score.png"), dpi=110)
    plt.close(fig)
    written.append("sweep_score")
    return written


def main(argv):
    if len(argv) < 2:
        print("usage: plot_sweep.py SWEEP_DIR [--today X,Y]", file=sys.stderr)
        return 2
    today = None
    if len(argv) == 4 and argv[2] == "--today":
        today = tuple(float(v) for v in argv[3].split(","))
    rows = load(argv[1])
    ranked = identify(rows)
    doc = write_identify(argv[1], ranked)
    heat_maps(argv[1], rows, ranked, today)
    print(CRITERION_TEXT)
    print(f"{'x':>6} {'y':>6} {'yaw':>5} {'T2':>6} {'score':>6} {'sigma':>6} {'T1 %':>5} {'T2 %':>5} {'T3 %':>5}")
    for e in ranked[:15]:
        if not math.isfinite(e["score"]):
            break
        print(f"{e['x']:6.3f} {e['y']:6.3f} {e['yaw_deg']:5.0f} {e['T2']:>6} {e['score']:6.3f} {e['sigma']:6.3f} "
              f"{e['r1']:5.1f} {e['r2']:5.1f} {e['r3']:5.1f}")
    print("chosen:", json.dumps(doc["chosen"]))
    print("held anywhere:", doc["held_anywhere"], " all at once somewhere:", doc["all_hold_somewhere"])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
