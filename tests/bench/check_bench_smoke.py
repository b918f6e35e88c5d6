#!/usr/bin/env python3
"""The benchmark's smoke run (ctest bench.smoke): scripts/bench.py --small must print every table
with a row of numbers for the one mesh it measures, and draw the plot. The peer (Blender) is not
among what the test suite installs: without it the Peer table must say it was not measured, and
with it carry a row. What `scripts/install-deps.sh --tests` installs must all have been found.
Timings are never checked."""
import json
import re
import shutil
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
# Every measured table has a row for the 5,856-triangle mesh whose first figure is a number.
have_blender = shutil.which("blender") is not None
tables = 5 if have_blender else 4
rows = re.findall(r"^\| 5,856 \| ([0-9][0-9,.]*) \|", report, re.MULTILINE)
if len(rows) != tables:
    sys.exit("expected a 5,856-triangle row with a number in each of the %d measured tables, found %d" % (tables, len(rows)))
peer_absent = "**Peer**: Blender Freestyle against inkview: not measured (Blender not installed)"
if have_blender == (peer_absent in report):
    sys.exit("Blender is %s but the Peer table %s" % (("installed", "says it is not") if have_blender else
                                                     ("not installed", "does not say it was not measured")))
# The suite's own dependencies: only the peer may be missing.
missing = [line for line in report.splitlines() if "is not installed" in line and not line.startswith("Blender")]
missing += [line for line in report.splitlines() if "built without" in line]
if missing:
    sys.exit("the benchmark lacks a tool the test suite installs: %s" % "; ".join(missing))
# The GPU note says only what is true of this run's machine.
machine = re.search(r"^Machine: (.*)$", report, re.MULTILINE).group(1)
if ("NVIDIA" in machine) == ("Not measured: an NVIDIA GPU" in report):
    sys.exit("the report's GPU note disagrees with its machine: %s" % machine)
try:
    import matplotlib  # noqa: F401
except ImportError:
    sys.exit("matplotlib is not installed (Debian: python3-matplotlib; scripts/install-deps.sh --tests installs it)")
if not (out / "bench.png").stat().st_size > 0:
    sys.exit("bench.png is empty")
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
if len(re.findall(r"^\| 5,856 \| ([0-9][0-9,.]*) \|", rerun, re.MULTILINE)) != tables:
    sys.exit("the --reuse-draw report lacks a row in some table")
if draw_row not in rerun.split("**Draw**")[1] or "from an earlier run" not in rerun:
    sys.exit("the --reuse-draw report does not carry the saved Draw row, or does not say it was reused")
# The reused tables name the run they came from.
saved_run = json.loads(saved.read_text())["run"]
if "the run of %s at revision %s" % (saved_run["date"], saved_run["revision"]) not in rerun:
    sys.exit("the --reuse-draw report does not name the run its tables came from")
if have_blender == (peer_absent in rerun):
    sys.exit("the --reuse-draw report's Peer table disagrees with the saved run")
print("bench smoke: ok")
