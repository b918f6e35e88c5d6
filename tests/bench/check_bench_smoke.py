#!/usr/bin/env python3
"""The benchmark's smoke run (ctest bench.smoke): scripts/bench.py --small must print every table
with a row of numbers for the one mesh it measures, and draw the plot when matplotlib is there.
Timings are never checked."""
import re
import subprocess
import sys
from pathlib import Path

bench, bin_dir, out = sys.argv[1], sys.argv[2], Path(sys.argv[3])
done = subprocess.run([sys.executable, bench, "--small", "--bin", bin_dir, "--out", str(out)],
                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
print(done.stdout)
if done.returncode != 0:
    sys.exit("bench.py failed with exit %d" % done.returncode)
report = (out / "bench.md").read_text()
for title in ("**Bake**", "**Size**", "**Load**", "**Draw**", "**Peer**"):
    if title not in report:
        sys.exit("bench.md has no %s table" % title)
# Every table has a row for the 5,856-triangle mesh whose first figure is a number.
rows = re.findall(r"^\| 5,856 \| ([0-9][0-9,.]*) \|", report, re.MULTILINE)
if len(rows) != 5:
    sys.exit("expected a 5,856-triangle row with a number in each of the 5 tables, found %d" % len(rows))
try:
    import matplotlib  # noqa: F401
    if not (out / "bench.png").stat().st_size > 0:
        sys.exit("matplotlib is installed but bench.png is empty")
except ImportError:
    print("matplotlib not installed: the plot is not checked")
# A rerun that reuses the draw and peer figures (--reuse-draw) must give the same five tables
# with the reused Draw row, and say that it reused them.
saved = out / "saved.json"
saved.write_text((out / "bench.json").read_text())
draw_row = re.search(r"^\| 5,856 \| [^\n]*$", report.split("**Draw**")[1], re.MULTILINE).group(0)
again = subprocess.run([sys.executable, bench, "--small", "--bin", bin_dir, "--out", str(out), "--reuse-draw", str(saved)],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
if again.returncode != 0:
    print(again.stdout)
    sys.exit("bench.py --reuse-draw failed with exit %d" % again.returncode)
rerun = (out / "bench.md").read_text()
if len(re.findall(r"^\| 5,856 \| ([0-9][0-9,.]*) \|", rerun, re.MULTILINE)) != 5:
    sys.exit("the --reuse-draw report lacks a row in some table")
if draw_row not in rerun.split("**Draw**")[1] or "from an earlier run" not in rerun:
    sys.exit("the --reuse-draw report does not carry the saved Draw row, or does not say it was reused")
print("bench smoke: ok")
