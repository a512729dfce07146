#!/usr/bin/env python3
"""Runs every topmod-cli line of docs/tutorial.md and checks the counts the text states.

Each ```sh block of the tutorial is followed, before the next block, by a sentence with the
counts of the mesh its commands make ("**8 vertices, 13 edges and 7 faces** (genus 0)"). Every
command of the block is run as written (in one scratch folder, in order, so that later steps
read the files earlier ones wrote; `assets/` is the project's), once more with --stats, and the
result must have exactly those counts. Every picture the text shows (tutorial/NAME.png) must be
one that a --render line of the page draws, and exist in docs/tutorial/.

usage: tutorial_test.py TOPMOD_CLI DOCS_DIR [--pictures]   (--pictures: copy the drawn
pictures into DOCS_DIR/tutorial/, to update them)
"""
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

COUNTS = re.compile(r"\*\*(\d+) vertices, (\d+) edges\s+and\s+(\d+) faces\*\*\s*\(genus (\d+)\)")


def blocks(text):
    """(commands, counts) for each sh block: counts from the text after it, up to the next block."""
    parts = re.split(r"```sh\n(.*?)```", text, flags=re.S)
    out = []
    for i in range(1, len(parts), 2):
        commands = [l.strip() for l in parts[i].splitlines() if l.strip()]
        m = COUNTS.search(parts[i + 1])
        out.append((commands, tuple(int(g) for g in m.groups()) if m else None))
    return out


def main():
    cli, docs = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    update = "--pictures" in sys.argv[3:]
    text = open(os.path.join(docs, "tutorial.md"), encoding="utf-8").read()
    failures = []
    drawn = set()
    with tempfile.TemporaryDirectory(prefix="topmod-tutorial-") as work:
        os.symlink(os.path.join(os.path.dirname(docs), "assets"), os.path.join(work, "assets"))
        found = blocks(text)
        if not found:
            failures.append("the tutorial has no commands")
        for commands, counts in found:
            if counts is None:
                failures.append(f"no counts stated after {commands[0]!r}")
                continue
            for line in commands:
                args = shlex.split(line)
                if args[0] != "topmod-cli":
                    failures.append(f"not a topmod-cli line: {line!r}")
                    continue
                run = subprocess.run([cli] + args[1:], cwd=work, capture_output=True, text=True)
                if run.returncode != 0:
                    failures.append(f"{line!r} failed ({run.returncode}): {run.stderr.strip()}")
                    continue
                if "--render" in args:
                    drawn.add(args[args.index("--render") + 1])
                # The same command once more, for the statistics of what it made.
                stats_args = [a for a in args[1:]]
                stats = subprocess.run([cli] + stats_args + ["--stats"], cwd=work, capture_output=True, text=True)
                try:
                    s = json.loads(stats.stdout)
                except json.JSONDecodeError:
                    failures.append(f"{line!r} --stats printed no JSON: {stats.stdout[:200]} {stats.stderr[:200]}")
                    continue
                got = (s["vertices"], s["edges"], s["faces"] - s.get("boundary_faces", 0), s["genus"])
                if got != counts:
                    failures.append(f"{line!r}: the text says V E F genus = {counts}, the command makes {got}")
        for picture in re.findall(r"\]\(tutorial/([^)]+\.png)\)", text):
            if picture not in drawn:
                failures.append(f"the picture {picture} is not drawn by any --render line")
            elif update:
                shutil.copy(os.path.join(work, picture), os.path.join(docs, "tutorial", picture))
            if not os.path.exists(os.path.join(docs, "tutorial", picture)):
                failures.append(f"docs/tutorial/{picture} is missing")
    for f in failures:
        print("FAIL:", f)
    if not failures:
        print(f"PASS: {sum(len(c) for c, _ in found)} commands of docs/tutorial.md, their counts as stated")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
