"""The cue-law study of `tovsim reproduce`: a figure and the report's table from the
summaries of DIR/cues/T* (the virtual people) and DIR/cues_passive/T* (a passive follower from
each person's grasp) in summary.json. Used by plot_figures.py.
"""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PATHS = ["T1", "T2", "T3"]
CONDITIONS = ["unguided", "guided_raw", "guided_admissible", "guided_effort"]
COLOURS = {"unguided": "#4c72b0", "guided_raw": "#dd8452", "guided_admissible": "#55a868", "guided_effort": "#c44e52"}


def _share(c, key):
    return 100.0 * c[key] / c["trials"] if c["trials"] else float("nan")


def _mean(c, key):
    x = c[key]
    return (x["mean"], x["ci95"] or 0.0) if x["n"] else (float("nan"), 0.0)


def figure(summary, save):
    """Per path: the share of admissible end grasps of the passive follower and of the people, H
    (people), predicted E and measured effort (people), one bar per condition."""
    panels = [("cues_passive", "admissible", "passive follower:\nadmissible end grasps (%)"),
              ("cues", "admissible", "virtual people:\nadmissible grasps (%)"),
              ("cues", "H", "virtual people: H\n(admissible, feasible)"),
              ("cues", "effort", "virtual people: predicted E (s)"),
              ("cues", "effort_measured", "virtual people: measured\neffort in MuJoCo (s)")]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.0 * len(panels), 3.6))
    width = 0.2
    for ax, (sub, key, title) in zip(axes, panels):
        for k, cond in enumerate(CONDITIONS):
            xs, ys, es = [], [], []
            for i, path in enumerate(PATHS):
                c = summary[sub][path]["conditions"].get(cond)
                if c is None:
                    continue
                xs.append(i + (k - 1.5) * width)
                if key == "admissible":
                    ys.append(_share(c, key))
                    es.append(0.0)
                else:
                    m, e = _mean(c, key)
                    ys.append(m)
                    es.append(e)
            ax.bar(xs, ys, width, yerr=es, color=COLOURS[cond], label=cond, capsize=2)
        ax.set_xticks(range(len(PATHS)))
        ax.set_xticklabels(PATHS)
        ax.set_title(title, fontsize=9)
        if key == "H":
            ax.set_yscale("log")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=len(CONDITIONS), fontsize=8, bbox_to_anchor=(0.5, 1.06))
    fig.tight_layout()
    save(fig, "cues")


def section(summary):
    """The report's lines: one table row per path and condition."""
    s = summary
    n = s["settings"].get("cue_trials")
    L = [f"## Beyond the paper: cue laws and objectives ({n} people per path and condition)\n",
         "Conditions: `unguided`; `guided_raw`, the paper's cue (eq. 19 on H); `guided_admissible`, H's gradient "
         "projected onto the tangent cone of the admissible grasps plus a restoring part; `guided_effort`, the same "
         "law on the torque effort E (inverse dynamics along the minimum-jerk path). The passive follower starts "
         "from the grasp each person aims at and lets the cue alone move the handle for 10 s: its end grasp is "
         "admissible or not with no person's own projection onto the set. Means +- 95 % CI over the admissible, "
         "feasible grasps (H, E) and the executed ones (measured effort: the integral of qfrc_actuator^T W "
         "qfrc_actuator dt).\n",
         "| path | condition | passive follower: admissible end | its H | people: admissible | feasible | H | "
         "predicted E (s) | measured effort (s) |",
         "|---|---|---|---|---|---|---|---|---|"]

    def ci(x, d):
        return "n/a" if x["n"] == 0 else f"{x['mean']:.{d}f} +- {x['ci95'] or 0:.{d}f}"

    for path in PATHS:
        for cond in CONDITIONS:
            p = s["cues_passive"][path]["conditions"].get(cond)
            c = s["cues"][path]["conditions"].get(cond)
            if p is None or c is None:
                continue
            L.append(f"| {path} | {cond} | {p['admissible']}/{p['trials']} | {ci(p['H'], 3)} | "
                     f"{c['admissible']}/{c['trials']} | {c['feasible']}/{c['trials']} | {ci(c['H'], 3)} | "
                     f"{ci(c['effort'], 0)} | {ci(c['effort_measured'], 0)} |")
    L.append("")
    L.append("![cue laws and objectives](figures/cues.png)\n")
    return L
