#!/usr/bin/env python3
"""Every `./build/release/tovsim` command in the README's bash blocks runs as shown and exits 0.

    check_readme_commands.py SOURCE_DIR TOVSIM_EXE

The commands run in a fresh folder that holds the source's scenarios, models, renders and scripts
(as links) and the program as ./build/release/tovsim, so their relative paths mean what they mean
in a checkout. Skipped, with the test that covers each: `reproduce` (minutes; the CLI reproduce
test and CI's own run), `live` (a window or a device; the live CLI tests), and the Slurm job
script (its variables, 1000 trials; the shard and merge test)."""
import os
import re
import subprocess
import sys
import tempfile

SKIPPED = {"reproduce": "Cli.ReproduceWritesEveryResultAndAKilledRunResumesToTheSameBytes",
           "live": "the LiveCli and StudyCli tests", "SLURM": "CliBatch.ShardedAndMergedEqualsUnsharded"}


def commands(readme):
    """The tovsim commands of the bash blocks, continuation lines joined, comments cut."""
    out, block, pending = [], False, ""
    for line in open(readme):
        if line.startswith("```"):
            block = line.strip() == "```bash"
            continue
        if not block:
            continue
        line = pending + line.rstrip("\n")
        if line.endswith("\\"):
            pending = line[:-1] + " "
            continue
        pending = ""
        if line.lstrip().startswith("./build/release/tovsim "):
            out.append(re.sub(r"\s+#.*$", "", line.strip()))
    return out


def main(src, exe):
    ran = skipped = 0
    with tempfile.TemporaryDirectory() as tmp:
        for d in ("scenarios", "models", "renders", "scripts"):
            os.symlink(os.path.join(src, d), os.path.join(tmp, d))
        os.makedirs(os.path.join(tmp, "build", "release"))
        os.symlink(exe, os.path.join(tmp, "build", "release", "tovsim"))
        for cmd in commands(os.path.join(src, "README.md")):
            sub = cmd.split()[1]
            why = SKIPPED.get(sub) or (SKIPPED["SLURM"] if "SLURM" in cmd else None)
            if why:
                print(f"skipped (covered by {why}): {cmd}")
                skipped += 1
                continue
            r = subprocess.run(["bash", "-c", cmd], cwd=tmp, capture_output=True, text=True, timeout=600)
            if r.returncode != 0:
                print(f"README command failed ({r.returncode}): {cmd}\n{r.stderr[-2000:]}")
                return 1
            print(f"ran: {cmd}")
            ran += 1
    if ran < 8:
        print(f"only {ran} commands found to run: the README's blocks changed shape")
        return 1
    print(f"README: {ran} tovsim commands ran as shown, {skipped} skipped")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
