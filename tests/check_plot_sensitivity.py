#!/usr/bin/env python3
"""renders/plot_sensitivity.py on a made-up collected table whose reductions are known in closed
form: each path and point has unguided H 10 and guided H 10 (1 - r / 100), joint speeds 1 and
1 - r / 200, so the script must report r and r / 2, and flag exactly the point that meets the
paper's three observations."""
import csv, json, os, subprocess, sys, tempfile

src = sys.argv[1]
want = {("T1", "1"): 45.0, ("T2", "1"): 85.0, ("T3", "1"): 2.0,   # point 1 reproduces all three
        ("T1", "2"): 45.0, ("T2", "2"): 70.0, ("T3", "2"): 2.0}   # point 2 misses T2
with tempfile.TemporaryDirectory() as tmp:
    table = os.path.join(tmp, "trials.csv")
    cols = ["folder", "scenario", "robot", "path", "seed", "overrides", "k", "trial", "condition", "feasible",
            "admissible", "executed", "H", "mean_joint_speed_rad_s"]
    with open(table, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for (path, k), r in want.items():
            for trial in range(3):
                for cond, h, v in (("unguided", 10.0, 1.0), ("guided", 10.0 * (1 - r / 100), 1.0 - r / 200)):
                    w.writerow([f"{path}/k={k}", f"exp2_{path}", "viper_s850", path, 1, f"k={k}", k, trial, cond,
                                1, 1, 1, h, v])
    paper = os.path.join(tmp, "summary.json")
    json.dump({"exp2": {t: {"paper": {"H_reduction_pct": h, "jointvel_reduction_pct": s}}
                        for t, h, s in (("T1", 40, 25), ("T2", 87, 63), ("T3", 0, 0))}}, open(paper, "w"))
    subprocess.run(["/usr/bin/python3", os.path.join(src, "renders/plot_sensitivity.py"), table,
                    os.path.join(tmp, "s"), paper], check=True)
    result = json.load(open(os.path.join(tmp, "s.json")))
    assert result["swept"] == ["k"], result["swept"]
    for p in result["points"]:
        k = p["point"]["k"]
        for t in ("T1", "T2", "T3"):
            assert abs(p["paths"][t]["H"] - want[(t, k)]) < 1e-9, (t, k, p["paths"][t])
            assert abs(p["paths"][t]["speed"] - want[(t, k)] / 2) < 1e-9, (t, k, p["paths"][t])
        assert p["reproduces_all_three"] == (k == "1"), p
    assert os.path.getsize(os.path.join(tmp, "s.png")) > 20000
    assert "1 of the 2 points reproduce all three" in open(os.path.join(tmp, "s.md")).read()
print("plot_sensitivity: the reductions and the reproducing point as made")
