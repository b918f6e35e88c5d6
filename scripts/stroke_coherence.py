#!/usr/bin/env python3
"""How steady inkview's strokes are over a sequence of frames (issue 15), from `--dump-strokes`.

Input: one dump file per frame, in frame order, either as paths or as a printf pattern:

  scripts/stroke_coherence.py [options] FRAME0 FRAME1 ...
  scripts/stroke_coherence.py [options] --pattern 'spin_%03d.strokes' --count 360 [--first 0]

Options: --radius PX (2), --short-under PX (10), --json OUT (the figures as JSON as well).

A dump has one JSON object a line (blank lines are skipped):
  {"pass": "outline"|"shadow"|"silhouette", "closed": true|false, "points": [[x, y, s, v], ...]}
x, y in pixels, s the brush parameter in pixels, v 1 (visible) or 0 (hidden). A closed chain
lists its points once round; its closing segment runs from the last point back to the first.

Words used below (tests/render/stroke_metrics.h applies the same definitions in C++):
  visible sample   a point with v = 1.
  visible segment  two consecutive points of a chain (and, for a closed chain of 2 or more
                   points, the last and the first), both visible.
  matchable piece  what samples of the previous frame are matched against: every visible
                   segment, with s interpolated linearly along it, except a closed chain's
                   closing segment where s wraps (|s_first - s_last| > 2 * its length + 1 px: s
                   is not continuous there, so no s can be read off it); and, as a piece of
                   zero length, every visible sample that ends no matchable segment.
  chain length     the sum of the lengths of all its segments (the closing one included).
  visible length   the sum of the lengths of its visible segments.
  stroke           a chain with at least one visible sample (fully hidden chains draw no ink
                   and take no part in the slide and lifetime figures).

Figures, per pass and for all passes together (matching never crosses passes):
  texture slide  for each visible sample p of frame f (f = 0 .. n-2), the nearest point q on a
                 matchable piece of the same pass in frame f+1 at distance <= radius (nearest in
                 pixels; on a tie in distance, the smaller slide); slide = |s(q) - s(p)|. Samples
                 with no such q count as unmatched. Median and 90th percentile over every
                 matched sample of every frame pair.
  lifetime       stroke S of frame f is *covered* at a visible sample by a stroke T of frame f+1
                 (same pass) when a matchable piece of T lies within radius of it. S continues as
                 the T that covers the most of S's visible samples, if that is >= 50% of them
                 (a tie: the T first in the file). When several strokes of f pick the same T,
                 the one with the most covered samples continues (a tie: the first in the file)
                 and the others end. A stroke's lifetime is the number of consecutive frames its
                 line of continuations spans; lines alive in frame 0 count from frame 0 and lines
                 alive in the last frame count their frames so far (both are cut short by the
                 sequence). Median and mean over every line.
  ink lifetime   the lifetime weighted by ink: every visible segment of every frame counts its
                 pixel length at the lifetime of the line its stroke belongs to (the whole line's
                 lifetime, not its age in that frame). That is each visible sample weighted by
                 half the length of each visible segment it ends, so a pixel of ink counts once
                 whatever the sample spacing, and a lone visible sample weighs nothing. The
                 weighted median is the smallest lifetime whose ink, together with the ink of
                 all shorter lifetimes, is at least half of all the ink; the weighted mean is
                 the sum of length * lifetime over the sum of length; and the share of the ink
                 whose line lives at least 30 frames (a fraction, 0 to 1).
  born / dying   per frame pair (f, f+1): the summed visible length of the strokes of f+1 that
                 continue none of f (born) and of the strokes of f that no stroke of f+1
                 continues (dying). Mean and maximum over the n-1 pairs.
  short pieces   per frame, the chains (hidden ones too) whose chain length is under
                 --short-under. Total over the frames and maximum in one frame.

Quantiles (median, 90th percentile) interpolate linearly between the sorted values at position
q * (count - 1); the ink median does not (above). A figure over nothing (the ink figures: over no
visible length) is null in the JSON and "-" in the table.

Output: a table on standard output, a row per pass and one for all passes; with --json also
  {"frames": N, "radius": PX, "short_under": PX, "passes": {"outline"|"shadow"|"silhouette"|"all": {
     "slide": {"median", "p90", "matched", "unmatched"}, "lifetime": {"strokes", "median", "mean",
     "ink_median", "ink_mean", "ink_share_30"},
     "born_length": {"mean", "max"}, "dying_length": {"mean", "max"},
     "short_pieces": {"total", "max_per_frame"}}}}
Exit status 0, 1 on a file that cannot be read or is not the format (the message names the file
and line), 2 on a bad command line.
"""
import argparse
import json
import math
import sys

PASSES = ("outline", "shadow", "silhouette")


class DumpError(Exception):
    pass


def read_dump(path):
    """The chains of one dump file: a list of (pass, closed, [(x, y, s, visible), ...])."""
    chains = []
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.readlines()
    except OSError as e:
        raise DumpError("%s: %s" % (path, e.strerror))
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        where = "%s:%d" % (path, number)
        try:
            chain = json.loads(line)
        except ValueError as e:
            raise DumpError("%s: not JSON (%s)" % (where, e))
        chains.append(check_chain(chain, where))
    return chains


def is_number(value):
    # type(), not isinstance(): true and false are ints to isinstance.
    return type(value) in (int, float) and math.isfinite(value)


def check_chain(chain, where):
    if not isinstance(chain, dict):
        raise DumpError("%s: a line must be a JSON object" % where)
    pass_name, closed, points = chain.get("pass"), chain.get("closed"), chain.get("points")
    if pass_name not in PASSES:
        raise DumpError("%s: \"pass\" must be one of %s, not %s" % (where, ", ".join(PASSES), json.dumps(pass_name)))
    if not isinstance(closed, bool):
        raise DumpError("%s: \"closed\" must be true or false" % where)
    if not isinstance(points, list):
        raise DumpError("%s: \"points\" must be a list" % where)
    out = []
    for i, p in enumerate(points):
        if not (isinstance(p, list) and len(p) == 4 and all(is_number(c) for c in p)):
            raise DumpError("%s: point %d must be [x, y, s, v], four numbers" % (where, i))
        if p[3] not in (0, 1):
            raise DumpError("%s: point %d: v must be 0 or 1" % (where, i))
        out.append((float(p[0]), float(p[1]), float(p[2]), p[3] == 1))
    return (pass_name, closed, out)


def segments_of(points, closed):
    """(a, b) index pairs of every segment of a chain, the closing one last."""
    n = len(points)
    pairs = [(i, i + 1) for i in range(n - 1)]
    if closed and n >= 2:
        pairs.append((n - 1, 0))
    return pairs


def seg_len(p, q):
    return math.hypot(q[0] - p[0], q[1] - p[1])


def chain_length(points, closed):
    return sum(seg_len(points[a], points[b]) for a, b in segments_of(points, closed))


def visible_length(points, closed):
    return sum(seg_len(points[a], points[b]) for a, b in segments_of(points, closed)
               if points[a][3] and points[b][3])


def pieces_of(points, closed):
    """The matchable pieces of a chain, each (ax, ay, as, bx, by, bs)."""
    pieces = []
    ends = set()
    n = len(points)
    for a, b in segments_of(points, closed):
        p, q = points[a], points[b]
        if not (p[3] and q[3]):
            continue
        if closed and a == n - 1 and abs(q[2] - p[2]) > 2 * seg_len(p, q) + 1:
            continue  # s wraps on the closing segment
        pieces.append((p[0], p[1], p[2], q[0], q[1], q[2]))
        ends.update((a, b))
    for i, p in enumerate(points):
        if p[3] and i not in ends:
            pieces.append((p[0], p[1], p[2], p[0], p[1], p[2]))
    return pieces


class Frame:
    """One frame's strokes of one pass, with a grid of cells `radius` wide over its pieces."""

    def __init__(self, chains, radius):
        self.radius = radius
        self.strokes = []  # (points, closed, visible sample count, visible length)
        self.piece_owner = []  # stroke index of each piece
        self.pieces = []
        self.grid = {}
        for points, closed in chains:
            visible = sum(1 for p in points if p[3])
            if visible == 0:
                continue
            index = len(self.strokes)
            self.strokes.append((points, closed, visible, visible_length(points, closed)))
            for piece in pieces_of(points, closed):
                self.add_piece(piece, index)

    def add_piece(self, piece, owner):
        # Into every cell that a stretch of at most one cell's length of it touches, so a long
        # diagonal piece fills a band of cells rather than its whole bounding box.
        k = len(self.pieces)
        ax, ay, as_, bx, by, bs = piece
        dx, dy = bx - ax, by - ay
        length2 = dx * dx + dy * dy
        # Kept with what near() needs ready: the direction, its squared length, the s step.
        self.pieces.append((ax, ay, dx, dy, length2, as_, bs - as_))
        self.piece_owner.append(owner)
        r = self.radius
        grid = self.grid
        steps = max(1, int(math.ceil(math.sqrt(length2) / r)))
        if steps == 1:  # most pieces: their bounding box's cells, each once
            for cx in range(int(math.floor(min(ax, bx) / r)), int(math.floor(max(ax, bx) / r)) + 1):
                for cy in range(int(math.floor(min(ay, by) / r)), int(math.floor(max(ay, by) / r)) + 1):
                    grid.setdefault((cx, cy), []).append(k)
            return
        cells = set()
        for j in range(steps):
            x0, x1 = ax + dx * j / steps, ax + dx * (j + 1) / steps
            y0, y1 = ay + dy * j / steps, ay + dy * (j + 1) / steps
            for cx in range(int(math.floor(min(x0, x1) / r)), int(math.floor(max(x0, x1) / r)) + 1):
                for cy in range(int(math.floor(min(y0, y1) / r)), int(math.floor(max(y0, y1) / r)) + 1):
                    cells.add((cx, cy))
        for cell in cells:
            grid.setdefault(cell, []).append(k)

    def near(self, x, y):
        """(distance, s, piece index) of every piece within radius of (x, y)."""
        r = self.radius
        cx, cy = int(math.floor(x / r)), int(math.floor(y / r))
        grid, pieces = self.grid, self.pieces
        candidates = set()
        for gx in (cx - 1, cx, cx + 1):
            for gy in (cy - 1, cy, cy + 1):
                cell = grid.get((gx, gy))
                if cell:
                    candidates.update(cell)
        found = []
        for k in candidates:
            ax, ay, dx, dy, length2, as_, ds = pieces[k]
            t = 0.0
            if length2 > 0:
                t = ((x - ax) * dx + (y - ay) * dy) / length2
                if t < 0.0:
                    t = 0.0
                elif t > 1.0:
                    t = 1.0
            d = math.hypot(x - (ax + t * dx), y - (ay + t * dy))
            if d <= r:
                found.append((d, as_ + t * ds, k))
        return found


def quantile(values, q):
    if not values:
        return None
    v = sorted(values)
    position = q * (len(v) - 1)
    low = int(math.floor(position))
    high = min(low + 1, len(v) - 1)
    return v[low] + (v[high] - v[low]) * (position - low)


def mean(values):
    return sum(values) / len(values) if values else None


def compare(now, then):
    """Slides of `now`'s visible samples against `then` (the next frame), and which stroke of
    `then` each stroke of `now` continues as (an index or None)."""
    slides = []
    unmatched = 0
    picks = []  # (stroke of now, stroke of then, covered count)
    for index, (points, _, visible, _) in enumerate(now.strokes):
        covered = {}
        for x, y, s, v in points:
            if not v:
                continue
            found = then.near(x, y)
            if not found:
                unmatched += 1
                continue
            best = min((d, abs(s_next - s)) for d, s_next, _ in found)
            slides.append(best[1])
            for owner in {then.piece_owner[k] for _, _, k in found}:
                covered[owner] = covered.get(owner, 0) + 1
        if covered:
            most = max(covered.values())
            target = min(t for t, c in covered.items() if c == most)
            if 2 * most >= visible:
                picks.append((index, target, most))
    continues = [None] * len(now.strokes)
    claimed = {}
    for index, target, most in picks:
        if target not in claimed or most > claimed[target][1]:
            claimed[target] = (index, most)
    for target, (index, _) in claimed.items():
        continues[index] = target
    return slides, unmatched, continues


def measure_pass(frames, radius, short_under):
    """The figures of one pass. `frames`: per frame, that pass's chains as (points, closed)."""
    built = [Frame(chains, radius) for chains in frames]
    slides, unmatched = [], 0
    born, dying = [], []
    lifetimes = []
    alive = []  # per stroke of the current frame, its line's frames so far
    # For the ink lifetime: every line's frames (known once it ends), the line of each stroke of
    # the current frame, and per frame and stroke (line, visible length).
    line_frames = []
    line_of = []
    ink = []
    if built:
        alive = [1] * len(built[0].strokes)
        line_of = list(range(len(built[0].strokes)))
        line_frames = [1] * len(built[0].strokes)
        ink += [(line, stroke[3]) for line, stroke in zip(line_of, built[0].strokes)]
    for f in range(len(built) - 1):
        now, then = built[f], built[f + 1]
        pair_slides, pair_unmatched, continues = compare(now, then)
        slides += pair_slides
        unmatched += pair_unmatched
        following = [1] * len(then.strokes)
        following_line = [None] * len(then.strokes)
        continued = set()
        dying_length = 0.0
        for index, target in enumerate(continues):
            if target is None:
                lifetimes.append(alive[index])
                dying_length += now.strokes[index][3]
            else:
                following[target] = alive[index] + 1
                following_line[target] = line_of[index]
                line_frames[line_of[index]] += 1
                continued.add(target)
        for t in range(len(then.strokes)):
            if following_line[t] is None:  # born: a line of its own
                following_line[t] = len(line_frames)
                line_frames.append(1)
            ink.append((following_line[t], then.strokes[t][3]))
        line_of = following_line
        born.append(sum((stroke[3] for t, stroke in enumerate(then.strokes) if t not in continued), 0.0))
        dying.append(dying_length)
        alive = following
    lifetimes += alive
    short = [sum(1 for points, closed in chains if chain_length(points, closed) < short_under) for chains in frames]
    ink = [(line_frames[line], length) for line, length in ink]
    return {"slides": slides, "unmatched": unmatched, "lifetimes": lifetimes, "ink": ink, "born": born,
            "dying": dying, "short": short}


def ink_figures(ink, long_lived=30):
    """Weighted median, weighted mean and the share living >= long_lived frames of (lifetime,
    visible length) pairs; all None when there is no length."""
    by_lifetime = {}
    for lifetime, length in ink:
        by_lifetime[lifetime] = by_lifetime.get(lifetime, 0.0) + length
    total = sum(by_lifetime.values())
    if not total > 0:
        return None, None, None
    median = None
    so_far = 0.0
    for lifetime in sorted(by_lifetime):
        so_far += by_lifetime[lifetime]
        if so_far >= total / 2:
            median = float(lifetime)
            break
    weighted = sum(lifetime * length for lifetime, length in by_lifetime.items()) / total
    share = sum(length for lifetime, length in by_lifetime.items() if lifetime >= long_lived) / total
    return median, weighted, share


def figures(raw):
    slides, lifetimes = raw["slides"], raw["lifetimes"]
    ink_median, ink_mean, ink_share = ink_figures(raw["ink"])
    return {
        "slide": {"median": quantile(slides, 0.5), "p90": quantile(slides, 0.9), "matched": len(slides),
                  "unmatched": raw["unmatched"]},
        "lifetime": {"strokes": len(lifetimes), "median": quantile(lifetimes, 0.5), "mean": mean(lifetimes),
                     "ink_median": ink_median, "ink_mean": ink_mean, "ink_share_30": ink_share},
        "born_length": {"mean": mean(raw["born"]), "max": max(raw["born"], default=None)},
        "dying_length": {"mean": mean(raw["dying"]), "max": max(raw["dying"], default=None)},
        "short_pieces": {"total": sum(raw["short"]), "max_per_frame": max(raw["short"], default=None)},
    }


def measure(dumps, radius=2.0, short_under=10.0):
    """The figures of a sequence of frames, each a list of chains as read_dump gives them."""
    per_pass = {}
    for name in PASSES:
        frames = [[(points, closed) for p, closed, points in chains if p == name] for chains in dumps]
        per_pass[name] = measure_pass(frames, radius, short_under)
    together = {
        "slides": [x for name in PASSES for x in per_pass[name]["slides"]],
        "unmatched": sum(per_pass[name]["unmatched"] for name in PASSES),
        "lifetimes": [x for name in PASSES for x in per_pass[name]["lifetimes"]],
        "ink": [x for name in PASSES for x in per_pass[name]["ink"]],
    }
    for key in ("born", "dying", "short"):
        together[key] = [sum(values) for values in zip(*(per_pass[name][key] for name in PASSES))]
    result = {"frames": len(dumps), "radius": radius, "short_under": short_under, "passes": {}}
    for name in PASSES:
        result["passes"][name] = figures(per_pass[name])
    result["passes"]["all"] = figures(together)
    return result


def table(result):
    def num(value, digits=2):
        if value is None:
            return "-"
        return ("%." + str(digits) + "f") % value if isinstance(value, float) else str(value)

    lines = ["%d frames, radius %s px, short under %s px" % (result["frames"], num(result["radius"]),
                                                              num(result["short_under"])),
             "%-10s %8s %8s %9s %9s %7s %8s %8s %7s %7s %7s %9s %9s %9s %9s %6s %6s" % (
                 "pass", "slide.5", "slide.9", "matched", "unmatched", "strokes", "life.5", "life.mu",
                 "ink.5", "ink.mu", "ink>=30", "born.mu", "born.max", "dying.mu", "dying.max", "short", "sh.max")]
    for name, f in result["passes"].items():
        sl, li, bo, dy, sh = f["slide"], f["lifetime"], f["born_length"], f["dying_length"], f["short_pieces"]
        lines.append("%-10s %8s %8s %9s %9s %7s %8s %8s %7s %7s %7s %9s %9s %9s %9s %6s %6s" % (
            name, num(sl["median"], 3), num(sl["p90"], 3), sl["matched"], sl["unmatched"], li["strokes"],
            num(li["median"], 1), num(li["mean"], 1), num(li["ink_median"], 1), num(li["ink_mean"], 1),
            num(li["ink_share_30"], 3), num(bo["mean"], 1), num(bo["max"], 1), num(dy["mean"], 1),
            num(dy["max"], 1), sh["total"], num(sh["max_per_frame"])))
    return "\n".join(lines)


def positive(text):
    value = float(text)
    if not (value > 0 and math.isfinite(value)):
        raise argparse.ArgumentTypeError("must be a positive number of pixels")
    return value


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("files", nargs="*", metavar="FRAME", help="dump files in frame order")
    parser.add_argument("--pattern", help="a printf pattern for the files, e.g. 'out/spin_%%03d.strokes'")
    parser.add_argument("--count", type=int, metavar="N", help="how many frames --pattern names")
    parser.add_argument("--first", type=int, default=0, metavar="K", help="the first frame number for --pattern (0)")
    parser.add_argument("--radius", type=positive, default=2.0, metavar="PX", help="matching distance in pixels (2)")
    parser.add_argument("--short-under", type=positive, default=10.0, metavar="PX",
                        help="a chain shorter than this many pixels is a short piece (10)")
    parser.add_argument("--json", metavar="OUT", help="also write the figures as JSON to OUT")
    args = parser.parse_args(argv)
    if args.pattern is not None:
        if args.files:
            parser.error("give either files or --pattern, not both")
        if args.count is None or args.count < 1:
            parser.error("--pattern needs --count N (1 or more)")
        try:
            paths = [args.pattern % (args.first + i) for i in range(args.count)]
        except (TypeError, ValueError):
            parser.error("--pattern must hold one integer conversion such as %03d")
    else:
        if args.count is not None:
            parser.error("--count is for --pattern")
        if not args.files:
            parser.error("no dump files given")
        paths = args.files
    try:
        dumps = [read_dump(path) for path in paths]
    except DumpError as e:
        print("stroke_coherence: %s" % e, file=sys.stderr)
        return 1
    result = measure(dumps, args.radius, args.short_under)
    print(table(result))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(result, out, indent=1)
            out.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
