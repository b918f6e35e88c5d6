#!/usr/bin/env python3
"""inkfin's benchmark: bake, size, load and draw against the tools people would use instead.

Meshes: samples/spot.obj subdivided (Loop) 0..5 times, 5,856 to 6.0M triangles, exported to OBJ
by `emesh export`, so every tool reads the same file. For each size, in the same run:

  bake   inkbake OBJ -> .emesh (wall clock, whole process) against tinyobjloader parsing the OBJ
         in-process (the floor of any OBJ converter) and gltfpack converting it to GLB;
  size   bytes per triangle of the .emesh, of gltfpack's GLB (default, quantized; and -noq), and
         of the paper's layout (each EVO four times, plus the fill's vertices and triangles);
  load   inkview headless start -> first frame against reading the file's bytes from the page
         cache plus the fixed cost of a context (EGL context + programs, measured on the
         smallest mesh), and against what a viewer without a bake does: import the OBJ and build
         the edges (inkbake's import + bake stages);
  draw   frame time per pass at 1024x1024 (inkview --bench), and the fin modes' GPU memory;
  anim   a generated skinned tube (scripts/make_skinned_tube.py, 100k to 1.6M triangles, one clip)
         baked from GLB: the pose stage's cost (the clip on the CPU, vertices and fins posed on
         the GPU) against a still fill+outline frame of the same mesh, and posed frames;
  peer   Blender's Freestyle (silhouette, border, crease) rendering the same OBJ at the same size:
         its line time (render with Freestyle - render without) against inkview's
         (fill+outline - fill).

Every figure is a median over several runs; every ratio is taken between figures of this run. The
bake's three tools run in turns (one of each per round) and its ratios are medians of the rounds'
ratios, because this kind of shared machine has slow spells that last several runs.
Writes OUT/bench.md (the tables), OUT/bench.json and OUT/bench.png (cost against size).

  scripts/bench.py [--small] [--out DIR] [--bin DIR] [--max-level N] [--runs N] [--reuse-draw JSON]
                   [--animation-only]
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def log(message):
    print(message, file=sys.stderr, flush=True)


def run(command, timeout=3600):
    """Runs a command; returns (seconds, stdout + stderr). Raises with the output on failure."""
    start = time.perf_counter()
    done = subprocess.run([str(c) for c in command], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=timeout)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError("%s failed (exit %d):\n%s" % (" ".join(map(str, command)), done.returncode,
                                                        done.stdout[-2000:]))
    return seconds, done.stdout


def median(values):
    return statistics.median(values) if values else None


def number(pattern, text, default=None):
    found = re.search(pattern, text)
    return float(found.group(1)) if found else default


class Tools:
    def __init__(self, bin_dir):
        self.inkbake = bin_dir / "inkbake"
        self.inkview = bin_dir / "inkview"
        self.emesh = bin_dir / "emesh"
        self.floor = bin_dir / "bench_floor"
        for tool in (self.inkbake, self.inkview, self.emesh, self.floor):
            if not tool.exists():
                sys.exit("bench: error: %s: not built (run scripts/build.sh -DINKFIN_BUILD_TESTS=ON)" % tool)
        self.gltfpack = shutil.which("gltfpack")
        self.blender = shutil.which("blender")
        done = subprocess.run([str(self.floor), "tinyobj", os.devnull, "1"], capture_output=True, text=True)
        self.has_tinyobj = "built without" not in done.stderr


def prepare(tools, level, work):
    """The OBJ for one size (spot subdivided `level` times, written by emesh export), and its
    triangle count."""
    obj = work / ("spot_L%d.obj" % level)
    source = work / ("spot_L%d.source.emesh" % level)
    if not obj.exists() or not source.exists():
        run([tools.inkbake, ROOT / "samples" / "spot.obj", "-o", source, "--subdivide", level, "--scheme", "loop",
             "--quiet"])
        run([tools.emesh, "export", source, obj])
    info = json.loads(run([tools.emesh, "info", source, "--json"])[1])
    return obj, info["triangles"]


def measure_bake(tools, obj, emesh_path, work, runs):
    """inkbake, tinyobjloader's parse and gltfpack, taken in turns: one of each per round, so a slow
    spell of a shared machine (they last tens of seconds here) hits all three alike. The ratios
    are medians of the rounds' own ratios."""
    walls, imports, bakes, writes, parses, packs = [], [], [], [], [], []
    glb = work / (obj.stem + ".glb")
    for _ in range(runs):
        seconds, out = run([tools.inkbake, obj, "-o", emesh_path, "-v"])
        walls.append(seconds * 1000)
        imports.append(number(r"import ([\d.]+) ms", out, 0))
        bakes.append(number(r"bake ([\d.]+) ms", out, 0))
        writes.append(number(r"write ([\d.]+) ms", out, 0))
        if tools.has_tinyobj:
            # Three parses in one process, the median: the first primes the allocator, so the
            # floor is a warm parse, stricter than the cold one a converter's process gets.
            parses.append(number(r"median_ms ([\d.]+)", run([tools.floor, "tinyobj", obj, 3])[1]))
        if tools.gltfpack:
            packs.append(run([tools.gltfpack, "-i", obj, "-o", glb])[0] * 1000)
    info = json.loads(run([tools.emesh, "info", emesh_path, "--json"])[1])
    row = {"inkbake_ms": median(walls), "import_ms": median(imports), "pipeline_ms": median(bakes),
           "write_ms": median(writes), "triangles": info["triangles"], "edges": info["edges"],
           "emesh_bytes": emesh_path.stat().st_size, "info": info, "tinyobj_ms": median(parses)}
    if parses:
        row["parse_ratio"] = median([w / p for w, p in zip(walls, parses)])
    if packs:
        row.update({"gltfpack_ms": median(packs), "glb_bytes": glb.stat().st_size,
                    "gltfpack_ratio": median([w / g for w, g in zip(walls, packs)])})
        run([tools.gltfpack, "-noq", "-i", obj, "-o", glb])
        row["glb_noq_bytes"] = glb.stat().st_size
        glb.unlink()
    return row


def section_bytes(info, tag):
    for section in info["sections"]:
        if section["tag"] == tag:
            return section["size"]
    return 0


def measure_load(tools, emesh_path, work, runs):
    fields = {"map_ms": r"map\+check ([\d.]+) ms", "context_ms": r"EGL context ([\d.]+) ms",
              "programs_ms": r"fill program\+stroke texture ([\d.]+) ms", "upload_ms": r"upload ([\d.]+) ms",
              "fins_ms": r"fin program\+layout ([\d.]+) ms", "draw_ms": r"first draw ([\d.]+) ms",
              "first_frame_ms": r"first frame ([\d.]+) ms after start"}
    samples = {name: [] for name in fields}
    for _ in range(runs):
        out = run([tools.inkview, emesh_path, "--headless", "-o", work / "load.png", "--size", "1024x1024",
                   "--passes", "fill,outline", "--profile"])[1]
        for name, pattern in fields.items():
            samples[name].append(number(pattern, out, 0))
    result = {name: median(values) for name, values in samples.items()}
    read = run([tools.floor, "read", emesh_path, runs])[1]
    result["read_ms"] = number(r"median_ms ([\d.]+)", read)
    return result


BENCH_CASES = {"fill": "fill", "outline_paper": "outline (paper, with depth pre-pass)",
               "outline_pulled": "outline (pulled, with depth pre-pass)",
               "outline_geometry": "outline (geometry, with depth pre-pass)",
               "fill_outline": "fill+outline (pulled)", "shadow": "shadow (with depth pre-pass)",
               "smooth_silhouette": "smooth-silhouette (with depth pre-pass)", "fill_marks": "fill+marks"}


def measure_draw(tools, emesh_path, work, frames, has_marks):
    out = run([tools.inkview, emesh_path, "--headless", "-o", work / "draw.png", "--size", "1024x1024",
               "--bench", frames])[1]
    result = {}
    for key, name in BENCH_CASES.items():
        result[key] = number(r"bench: %s\s+median\s+([\d.]+) ms" % re.escape(name), out)
    if not has_marks:
        result["fill_marks"] = None
    memory = re.search(r"fin extra: paper (\d+), pulled (\d+), geometry (\d+)", out)
    if memory:
        result["fin_bytes"] = {"paper": int(memory.group(1)), "pulled": int(memory.group(2)),
                               "geometry": int(memory.group(3))}
    mesh = re.search(r"mesh buffers (\d+) bytes", out)
    result["mesh_gpu_bytes"] = int(mesh.group(1)) if mesh else None
    return result


ANIMATED_TRIANGLES = [100_000, 400_000, 1_600_000]
POSE_CASES = {"pose_ms": "pose stage (clip 0, a new time each frame)", "still_ms": "fill+outline (pulled)",
              "posed_ms": "posed fill+outline (pulled)", "posed_all_ms": "posed fill+outline+shadow+silhouette"}


def measure_animated(tools, work, triangles, frames):
    """The pose stage against a still frame, on a skinned tube of about `triangles` triangles."""
    glb, emesh_path = work / ("tube_%d.glb" % triangles), work / ("tube_%d.emesh" % triangles)
    run([sys.executable, ROOT / "scripts" / "make_skinned_tube.py", glb, "--triangles", triangles])
    run([tools.inkbake, glb, "-o", emesh_path, "--quiet"])
    info = json.loads(run([tools.emesh, "info", emesh_path, "--json"])[1])
    out = run([tools.inkview, emesh_path, "--headless", "-o", work / "tube.png", "--size", "1024x1024",
               "--bench", frames])[1]
    row = {"triangles": info["triangles"], "joints": info.get("joints"),
           "anim_bytes": sum(section_bytes(info, tag) or 0 for tag in ("NODE", "JNTS", "SKIN", "BIND", "CLIP", "CHAN",
                                                                  "SAMP", "KEYS"))}
    for key, name in POSE_CASES.items():
        row[key] = number(r"bench: %s\s+median\s+([\d.]+) ms" % re.escape(name), out)
    glb.unlink()
    emesh_path.unlink()
    return row


def animation_table(rows, machine):
    lines = ["**Animation**: the pose stage (a skinned tube, 8 joints, a new time of its clip every frame) "
             "against a still fill+outline frame of the same mesh, 1024×1024, " + machine + "; medians", "",
             "| triangles | pose stage ms | still fill+outline ms | posed fill+outline ms | pose / still frame "
             "| posed, every surface pass ms | animation bytes / vertex |",
             "|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        share = r["pose_ms"] / r["still_ms"] if r.get("pose_ms") and r.get("still_ms") else None
        vertices = r["triangles"] / 2.0
        lines.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            "{:,}".format(r["triangles"]), fmt(r.get("pose_ms"), 2), fmt(r.get("still_ms"), 2),
            fmt(r.get("posed_ms"), 2), "%.0f%%" % (100 * share) if share is not None else "–",
            fmt(r.get("posed_all_ms"), 2), fmt(r["anim_bytes"] / vertices, 0) if r.get("anim_bytes") else "–"))
    return "\n".join(lines) + "\n"


def measure_blender(tools, obj, work, runs):
    script = ROOT / "scripts" / "bench" / "blender_freestyle.py"
    out = run([tools.blender, "-b", "--factory-startup", "-noaudio", "--python-exit-code", "1", "-P", script, "--",
               obj, 1024, work / "freestyle.png", runs], timeout=7200)[1]
    with_lines = number(r"freestyle_ms ([\d.]+)", out)
    plain = number(r"plain_ms ([\d.]+)", out)
    if with_lines is None or plain is None:
        raise RuntimeError("blender printed no timings:\n" + out[-2000:])
    return {"freestyle_ms": with_lines, "plain_ms": plain, "lines_ms": with_lines - plain}


# What measure_draw and measure_blender add to a row (what --reuse-draw copies).
DRAW_AND_PEER_KEYS = {"fill", "fill_outline", "mesh_gpu_bytes", "outline_paper", "outline_pulled", "outline_geometry", "smooth_silhouette", "shadow",
                      "fill_marks", "fin_bytes", "freestyle_ms", "plain_ms", "lines_ms", "blender_version"}


def fmt(value, digits=1):
    if value is None:
        return "—"
    if isinstance(value, int) or abs(value) >= 100:
        return "{:,.0f}".format(value)
    return "{:.{}f}".format(value, digits)


def ratio(a, b):
    return "%.2f×" % (a / b) if a is not None and b else "—"


def paired_ratio(row, key, peer_key):
    """The median of the rounds' ratios; rows saved before rounds were paired have only medians."""
    if row.get(key) is not None:
        return "%.2f×" % row[key]
    return ratio(row["inkbake_ms"], row.get(peer_key))


def tables(rows, fixed_ms, machine, peer_missing=None):
    """The report's five tables. `peer_missing` says why the peer was not measured, if it was not."""
    lines = ["Machine: %s. Medians; ratios are between figures of this run." % machine, ""]
    lines += ["**Bake** (whole `inkbake` process, OBJ in, .emesh written and synced; the three tools run in "
              "turns, and each ratio is the median of the rounds' ratios)", "",
              "| triangles | inkbake ms | M tri/s | tinyobjloader parse ms | inkbake ÷ parse | gltfpack ms | inkbake ÷ gltfpack |",
              "|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append("| {:,} | {} | {} | {} | {} | {} | {} |".format(
            r["triangles"], fmt(r["inkbake_ms"]), fmt(r["triangles"] / r["inkbake_ms"] / 1000, 2),
            fmt(r.get("tinyobj_ms")), paired_ratio(r, "parse_ratio", "tinyobj_ms"), fmt(r.get("gltfpack_ms")),
            paired_ratio(r, "gltfpack_ratio", "gltfpack_ms")))
    lines += ["", "**Size** (bytes per triangle)", "",
              "| triangles | .emesh | GLB (gltfpack) | GLB (gltfpack -noq) | paper layout (EVO ×4) |",
              "|---:|---:|---:|---:|---:|"]
    for r in rows:
        t = r["triangles"]
        lines.append("| {:,} | {} | {} | {} | {} |".format(
            t, fmt(r["emesh_bytes"] / t), fmt(r["glb_bytes"] / t) if r.get("glb_bytes") else "—",
            fmt(r["glb_noq_bytes"] / t) if r.get("glb_noq_bytes") else "—", fmt(r["paper_bytes"] / t)))
    lines += ["", "**Load** (inkview headless, fill+outline, 1024×1024). Fixed cost %s ms: start → first frame of "
              "a 12-triangle cube (EGL context, programs, Mesa's shader compile at the first draw)." % fmt(fixed_ms), "",
              "| triangles | start → first frame ms | read bytes ms | (first frame − fixed) ÷ read | map+check ms | upload ms | first draw ms | OBJ import + edges ms | OBJ path ÷ baked path |",
              "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        variable = r["first_frame_ms"] - fixed_ms
        obj_path = r["import_ms"] + r["pipeline_ms"]
        # Below the noise of the fixed cost the ratio says nothing: shown as such.
        load_ratio = ratio(variable, r["read_ms"]) if variable > 0.05 * fixed_ms else "(in the fixed cost's noise)"
        lines.append("| {:,} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
            r["triangles"], fmt(r["first_frame_ms"]), fmt(r["read_ms"], 2), load_ratio,
            fmt(r["map_ms"], 2), fmt(r["upload_ms"]), fmt(r["draw_ms"]), fmt(obj_path),
            ratio(obj_path + fixed_ms + r["draw_ms"], r["first_frame_ms"])))
    lines += ["", "**Draw** (ms per frame, 1024×1024; passes with a depth pre-pass when drawn alone)", "",
              "| triangles | fill | outline paper | outline pulled | outline geometry | smooth silhouette | shadow | fill+marks | fin memory paper / pulled / geometry (MB) |",
              "|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        fins = r.get("fin_bytes") or {}
        memory = " / ".join(fmt(fins.get(k, 0) / 1e6, 2) for k in ("paper", "pulled", "geometry")) if fins else "—"
        lines.append("| {:,} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
            r["triangles"], fmt(r["fill"]), fmt(r["outline_paper"]), fmt(r["outline_pulled"]),
            fmt(r["outline_geometry"]), fmt(r["smooth_silhouette"]), fmt(r["shadow"]), fmt(r["fill_marks"]), memory))
    if peer_missing:
        lines += ["", "**Peer**: Blender Freestyle against inkview: not measured (%s)" % peer_missing]
        return "\n".join(lines) + "\n"
    lines += ["", "**Peer**: Blender %s Freestyle (silhouette, border, crease; Cycles 1 sample underneath) against "
              "inkview, 1024×1024" % (rows[0].get("blender_version") or ""), "",
              "| triangles | Blender render with lines ms | without ms | Freestyle lines ms | inkview outline ms (%s fins, its default here, + depth pre-pass) | Freestyle ÷ inkview |" % default_fins(machine),
              "|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        # The outline pass alone, with the depth pre-pass it needs for hidden lines: what
        # Freestyle's line time (its own visibility included) compares with.
        inkview_lines = r.get("outline_" + default_fins(machine))
        lines.append("| {:,} | {} | {} | {} | {} | {} |".format(
            r["triangles"], fmt(r.get("freestyle_ms")), fmt(r.get("plain_ms")), fmt(r.get("lines_ms")),
            fmt(inkview_lines), ratio(r.get("lines_ms"), inkview_lines)))
    return "\n".join(lines) + "\n"


def default_fins(machine):
    """The fin mode inkview uses without --fins on this machine's renderer (pass_outline.h)."""
    return "geometry" if "llvmpipe" in machine or "softpipe" in machine else "pulled"


def plot(rows, fixed_ms, path, machine, draw_reused=False):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        log("bench: matplotlib is not installed (Debian: python3-matplotlib): no plot")
        return False
    x = [r["triangles"] for r in rows]
    fins = default_fins(machine)
    figure, axes = plt.subplots(2, 2, figsize=(12, 9))
    panels = [
        (axes[0][0], "Bake: OBJ in, file out", [("inkbake", "inkbake_ms"), ("tinyobjloader parse only", "tinyobj_ms"),
                                                 ("gltfpack to GLB", "gltfpack_ms")]),
        (axes[0][1], "Load: start to first frame", [("inkview start → first frame", "first_frame_ms"),
                                                     ("read the .emesh bytes", "read_ms"),
                                                     ("OBJ import + edges (no bake)", "obj_path_ms")]),
        (axes[1][0], "Draw at 1024×1024 (llvmpipe)", [("fill", "fill"), ("outline (%s fins)" % fins, "outline_" + fins),
                                                       ("smooth silhouette", "smooth_silhouette"), ("shadow", "shadow"),
                                                       ("fill+marks", "fill_marks")]),
        (axes[1][1], "Lines: Blender Freestyle vs inkview", [("Freestyle lines", "lines_ms"),
                                                              ("inkview outline + depth pre-pass", "outline_" + fins)]),
    ]
    for r in rows:
        r["obj_path_ms"] = r["import_ms"] + r["pipeline_ms"]
    for axis, title, series in panels:
        for label, key in series:
            points = [(r["triangles"], r[key]) for r in rows if r.get(key)]
            if points:
                axis.plot(*zip(*points), marker="o", label=label)
        if title.startswith("Load"):
            axis.axhline(fixed_ms, color="gray", linestyle=":", label="fixed cost (a cube's first frame)")
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("triangles")
        axis.set_ylabel("ms")
        axis.set_title(title)
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=8)
    figure.suptitle("inkfin benchmark (medians, one run of scripts/bench.py%s)" %
                    ("; the lower half from an earlier run" if draw_reused else ""))
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    return True


def this_run(machine):
    """What names this run when a later one reuses its figures: when, at which revision, where."""
    try:
        revision = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                                  text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        revision = "unknown"
    return {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "revision": revision, "machine": machine}


def describe_run(saved, path):
    run_info = saved.get("run")
    if not run_info:
        return "%s (saved before runs were named: date and revision unknown)" % path.name
    return "the run of %s at revision %s on %s (%s)" % (run_info["date"], run_info["revision"], run_info["machine"],
                                                       path.name)


def machine_name(tools, work):
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    renderer = "?"
    try:
        probe = work / "probe.png"
        out = run([tools.inkview, ROOT / "tests" / "format" / "golden" / "cube_v1.emesh", "--headless", "-o",
                   probe, "--size", "8x8", "--profile"])[1]
        probe.unlink()
        found = re.search(r"profile: (.+?\)), [\d.]+ \(Core", out)
        renderer = found.group(1) if found else "?"
    except (RuntimeError, OSError):
        pass
    return "%s, %d cores, GL renderer %s" % (cpu, os.cpu_count() or 0, renderer)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--small", action="store_true", help="one small size, one run each: the test suite's smoke run")
    parser.add_argument("--out", type=Path, default=ROOT / "bench-out", help="output folder (default: bench-out/)")
    parser.add_argument("--bin", type=Path, default=ROOT / "build" / "bin", help="the built programs")
    parser.add_argument("--max-level", type=int, default=5, help="largest subdivision level of spot (5: 6.0M triangles)")
    parser.add_argument("--runs", type=int, default=5,
                        help="rounds per bake figure; runs per load and draw figure below 1M triangles (3 above)")
    parser.add_argument("--blender-max-triangles", type=int, default=1_600_000,
                        help="largest mesh given to Blender (its Freestyle takes minutes above)")
    parser.add_argument("--marks-max-triangles", type=int, default=1_600_000,
                        help="largest mesh baked with --field --marks for the marks pass (the field solve is slow)")
    parser.add_argument("--reuse-draw", type=Path, metavar="JSON",
                        help="take the draw and peer figures (the slow half: every pass, Blender) from a saved "
                             "bench.json instead of measuring them; bake, size and load are measured. For a rerun "
                             "after work on the converter, when the renderer did not change; the report says so")
    parser.add_argument("--from-json", type=Path,
                        help="no measuring: redo the tables and the plot from an earlier run's bench.json")
    parser.add_argument("--animation-only", action="store_true",
                        help="only the Animation table (the skinned tubes), written to OUT/animation.md")
    args = parser.parse_args()

    if args.from_json:
        saved = json.loads(args.from_json.read_text())
        args.out.mkdir(parents=True, exist_ok=True)
        report = "## inkfin benchmark\n\n" + tables(saved["rows"], saved["fixed_context_ms"], saved.get("machine", "?"),
                                                     saved.get("peer_missing"))
        if saved.get("animated"):
            report += "\n" + animation_table(saved["animated"], saved.get("machine", "?"))
        report += saved.get("notes", "")
        (args.out / "bench.md").write_text(report)
        plot(saved["rows"], saved["fixed_context_ms"], args.out / "bench.png", saved.get("machine", "?"),
             "from an earlier run" in saved.get("notes", ""))
        print(report)
        return

    reused, reused_run = {}, None
    if args.reuse_draw:
        saved = json.loads(args.reuse_draw.read_text())
        reused_run = saved
        for saved_row in saved["rows"]:
            reused[saved_row["triangles"]] = {k: v for k, v in saved_row.items() if k in DRAW_AND_PEER_KEYS}
    tools = Tools(args.bin)
    args.out.mkdir(parents=True, exist_ok=True)
    work = args.out / "work"
    work.mkdir(exist_ok=True)
    animated_sizes = [20_000] if args.small else ANIMATED_TRIANGLES
    if args.animation_only:
        machine = machine_name(tools, work)
        animated = [measure_animated(tools, work, n, 2 if args.small else 5) for n in animated_sizes]
        report = "## inkfin benchmark: animation\n\n" + animation_table(animated, machine)
        (args.out / "animation.md").write_text(report)
        print(report)
        return
    levels = [0] if args.small else list(range(args.max_level + 1))
    blender_version = None
    peer_missing = None if tools.blender else "Blender not installed"
    if tools.blender:
        try:
            blender_version = run([tools.blender, "--version"])[1].split("\n")[0].replace("Blender ", "")
        except RuntimeError:
            tools.blender = None
            peer_missing = "blender --version failed"
    if reused_run is not None:
        # The peer's figures come from the saved run, and with them its reason for having none.
        peer_missing = reused_run.get("peer_missing") if "peer_missing" in reused_run else (
            None if any(r.get("lines_ms") is not None for r in reused_run["rows"]) else "not in the saved run")

    # The fixed cost of showing anything: start -> first frame of a 12-triangle cube (context,
    # programs, Mesa's shader compile at the first draw, a 1024x1024 clear).
    fixed = measure_load(tools, ROOT / "tests" / "format" / "golden" / "cube_v1.emesh", work, 1 if args.small else args.runs)
    fixed_ms = fixed["first_frame_ms"]
    log("bench: fixed cost (a cube's first frame) %.1f ms, of which EGL context %.1f ms" % (fixed_ms, fixed["context_ms"]))

    rows = []
    for level in levels:
        obj, triangles = prepare(tools, level, work)
        emesh_path = work / ("spot_L%d.emesh" % level)
        runs = 1 if args.small else (args.runs if triangles < 1_000_000 else 3)
        log("bench: %s triangles, %d runs per figure" % ("{:,}".format(triangles), runs))
        # The bake's rounds are paired (see measure_bake), so they keep the full count at every size.
        row = measure_bake(tools, obj, emesh_path, work, 1 if args.small else args.runs)
        info = row.pop("info")
        row["paper_bytes"] = (section_bytes(info, "VERT") + section_bytes(info, "TRIS") +
                              4 * section_bytes(info, "EVOS"))
        row.update(measure_load(tools, emesh_path, work, runs))
        if args.reuse_draw:
            if row["triangles"] not in reused:
                raise SystemExit("bench: %s holds no row with %d triangles" % (args.reuse_draw, row["triangles"]))
            row.update(reused[row["triangles"]])
            rows.append(row)
            continue
        has_marks = row["triangles"] <= args.marks_max_triangles
        draw_file = emesh_path
        if has_marks:
            draw_file = work / ("spot_L%d.marks.emesh" % level)
            run([tools.inkbake, obj, "-o", draw_file, "--field", "--marks", 20000, "--quiet"])
        row.update(measure_draw(tools, draw_file, work, 2 if args.small else (5 if runs > 3 else 3), has_marks))
        if tools.blender and row["triangles"] <= args.blender_max_triangles:
            row.update(measure_blender(tools, obj, work, 1 if args.small else min(runs, 3)))
            row["blender_version"] = blender_version
        rows.append(row)
        if draw_file != emesh_path:
            draw_file.unlink()
    machine = machine_name(tools, work)
    animated = [measure_animated(tools, work, n, 2 if args.small else 5) for n in animated_sizes]
    notes = ""
    if not tools.gltfpack:
        notes += "\ngltfpack is not installed (Debian: gltfpack): its columns are empty.\n"
    if peer_missing == "Blender not installed" and not args.reuse_draw:
        notes += "\nBlender is not installed (Debian: blender; `scripts/install-deps.sh --bench` installs it): the peer was not measured.\n"
    if not tools.has_tinyobj:
        notes += "\nbench_floor was built without tinyobjloader (Debian: libtinyobjloader-dev).\n"
    if args.reuse_draw:
        notes += ("\nThe Draw and Peer tables (and the plot's lower half) are from an earlier run, %s, reused "
                  "(--reuse-draw) because the passes' drawing code had not changed since; the Bake, Size and "
                  "Load tables are this run's.\n" % describe_run(reused_run, args.reuse_draw))
    if "NVIDIA" not in machine:
        notes += ("\nNot measured: an NVIDIA GPU at 1920×1080 for 1M–10M triangles (no such machine was at hand; "
                  "inkview --headless --bench runs there unchanged).\n")
    report = "## inkfin benchmark\n\n" + tables(rows, fixed_ms, machine, peer_missing) + "\n" + \
        animation_table(animated, machine) + notes
    (args.out / "bench.md").write_text(report)
    (args.out / "bench.json").write_text(json.dumps({"fixed_context_ms": fixed_ms, "machine": machine, "notes": notes,
                                                     "run": this_run(machine), "peer_missing": peer_missing,
                                                     "rows": rows, "animated": animated}, indent=1))
    plotted = plot(rows, fixed_ms, args.out / "bench.png", machine, bool(args.reuse_draw))
    print(report)
    print("bench: wrote %s%s" % (args.out / "bench.md", " and bench.png" if plotted else ""))


if __name__ == "__main__":
    main()
