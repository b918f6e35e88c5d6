// stroke_dump.h and stroke_metrics.h on synthetic strokes whose figures are worked out by hand
// in the comments, and scripts/stroke_coherence.py held against them on frames written here.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_command.h"
#include "stroke_dump.h"
#include "stroke_metrics.h"

namespace inkfin_test {
namespace {

// A straight open stroke from (x0, y0), `count` points `step` px apart along (dx, dy) (a unit
// vector), s = s0 + the distance from the first point: the brush follows arc length.
Stroke line(const std::string& pass, double x0, double y0, double dx, double dy, int count, double step = 1,
            double s0 = 0) {
    Stroke stroke{pass, false, {}};
    for (int i = 0; i < count; ++i)
        stroke.points.push_back({x0 + dx * step * i, y0 + dy * step * i, s0 + step * i, true});
    return stroke;
}

StrokeDump dump_of(std::vector<Stroke> strokes) { return StrokeDump{std::move(strokes)}; }

TEST(StrokeDump, ReadsTheFormatAndSkipsBlankLines) {
    StrokeDump d = parse_stroke_dump(
        "{\"pass\": \"outline\", \"closed\": true, \"points\": [[1, 2.5, 3, 1], [4, 5, 6e1, 0]]}\n"
        "\n"
        "{\"pass\": \"shadow\", \"closed\": false, \"points\": []}\n",
        "frame.strokes");
    ASSERT_EQ(d.strokes.size(), 2u);
    EXPECT_EQ(d.strokes[0].pass, "outline");
    EXPECT_TRUE(d.strokes[0].closed);
    ASSERT_EQ(d.strokes[0].points.size(), 2u);
    EXPECT_EQ(d.strokes[0].points[0].y, 2.5);
    EXPECT_TRUE(d.strokes[0].points[0].visible);
    EXPECT_EQ(d.strokes[0].points[1].s, 60);
    EXPECT_FALSE(d.strokes[0].points[1].visible);
    EXPECT_EQ(d.strokes[1].pass, "shadow");
    EXPECT_FALSE(d.strokes[1].closed);
    EXPECT_TRUE(d.strokes[1].points.empty());
}

TEST(StrokeDump, WritesWhatItReads) {
    StrokeDump d = dump_of({line("silhouette", 0.1, 1.0 / 3, 0.6, 0.8, 5, 0.7, 12.25)});
    d.strokes[0].points[2].visible = false;
    StrokeDump back = parse_stroke_dump(format_stroke_dump(d), "written");
    ASSERT_EQ(back.strokes.size(), 1u);
    ASSERT_EQ(back.strokes[0].points.size(), 5u);
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(back.strokes[0].points[i].x, d.strokes[0].points[i].x);  // exact: shortest round-trip form
        EXPECT_EQ(back.strokes[0].points[i].y, d.strokes[0].points[i].y);
        EXPECT_EQ(back.strokes[0].points[i].s, d.strokes[0].points[i].s);
        EXPECT_EQ(back.strokes[0].points[i].visible, d.strokes[0].points[i].visible);
    }
}

// The message names the file and the line, whatever is wrong on it.
void expect_complaint(const std::string& bad_line, const std::string& words) {
    std::string text = "{\"pass\": \"outline\", \"closed\": false, \"points\": [[0, 0, 0, 1]]}\n\n" + bad_line + "\n";
    try {
        parse_stroke_dump(text, "f7.strokes");
        ADD_FAILURE() << "accepted " << bad_line;
    } catch (const std::runtime_error& e) {
        std::string message = e.what();
        EXPECT_EQ(message.rfind("f7.strokes:3: ", 0), 0u) << message;
        EXPECT_NE(message.find(words), std::string::npos) << message;
    }
}

TEST(StrokeDump, NamesTheFileAndLineOfABadLine) {
    expect_complaint("{\"pass\": \"outline\", \"closed\": false, \"points\": [[0, 0, 0, 1]", "not JSON");
    expect_complaint("[1, 2]", "JSON object");
    expect_complaint("{\"pass\": \"hatch\", \"closed\": false, \"points\": []}", "\"pass\"");
    expect_complaint("{\"closed\": false, \"points\": []}", "\"pass\"");
    expect_complaint("{\"pass\": \"shadow\", \"closed\": 1, \"points\": []}", "\"closed\"");
    expect_complaint("{\"pass\": \"shadow\", \"closed\": false, \"points\": {}}", "\"points\"");
    expect_complaint("{\"pass\": \"shadow\", \"closed\": false, \"points\": [[0, 0, 1]]}", "point 0");
    expect_complaint("{\"pass\": \"shadow\", \"closed\": false, \"points\": [[0, 0, 0, 1], [0, \"1\", 0, 1]]}",
                     "point 1");
    expect_complaint("{\"pass\": \"shadow\", \"closed\": false, \"points\": [[0, 0, 0, 0.5]]}", "v must be 0 or 1");
}

TEST(StrokeDump, NamesAFileThatCannotBeRead) {
    std::string path = fresh_dir("stroke_dump") + "/missing.strokes";
    try {
        read_stroke_dump(path);
        ADD_FAILURE() << "read a missing file";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

TEST(StrokeMetrics, ChainLengthCountsTheClosingSegmentOfAClosedChain) {
    // A 3-4-5 right triangle: open, the two legs; closed, the perimeter.
    Stroke triangle{"outline", false, {{0, 0, 0, true}, {3, 0, 3, true}, {3, 4, 7, true}}};
    EXPECT_DOUBLE_EQ(chain_length(triangle), 7);
    triangle.closed = true;
    EXPECT_DOUBLE_EQ(chain_length(triangle), 12);
    // Hiding the corner (3, 0) hides both legs; the hypotenuse stays.
    triangle.points[1].visible = false;
    EXPECT_DOUBLE_EQ(visible_length(triangle), 5);
    EXPECT_DOUBLE_EQ(chain_length(triangle), 12);
}

TEST(StrokeMetrics, QuantilesInterpolateBetweenSortedValues) {
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);   // position 1.5
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.9), 3.7);   // position 2.7: 3 + 0.7
    EXPECT_DOUBLE_EQ(quantile({7}, 0.9), 7);
    EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(TextureSlide, ALineMovedAcrossItselfWithItsSKeptDoesNotSlide) {
    // A horizontal line moved 0.3 px down, and a diagonal one 0.3 px across: every point's
    // nearest partner is straight across, 0.3 px away, with the same s.
    double c = std::sqrt(0.5);
    StrokeDump now = dump_of({line("outline", 10, 20, 1, 0, 21), line("shadow", 40, 40, c, c, 15)});
    StrokeDump next = dump_of({line("outline", 10, 20.3, 1, 0, 21), line("shadow", 40 - 0.3 * c, 40 + 0.3 * c, c, c, 15)});
    SlideStats slide = texture_slide(now, next);
    EXPECT_EQ(slide.matched(), 36);
    EXPECT_EQ(slide.unmatched, 0);
    EXPECT_NEAR(slide.median(), 0, 1e-9);
    EXPECT_NEAR(slide.p90(), 0, 1e-9);
    EXPECT_EQ(texture_slide(now, next, "outline").matched(), 21);
    EXPECT_EQ(texture_slide(now, next, "silhouette").matched(), 0);
}

TEST(TextureSlide, SampleSpacingDoesNotMatter) {
    // The same line sampled every 1 px, then every 0.7 px: s read between samples is exact.
    SlideStats slide = texture_slide(dump_of({line("outline", 0, 0, 1, 0, 21)}),
                                     dump_of({line("outline", 0, 0.5, 1, 0, 29, 0.7)}));
    EXPECT_EQ(slide.matched(), 21);  // the last point, x = 20, lies 0.4 px past the next line's end at 19.6
    EXPECT_NEAR(slide.p90(), 0, 1e-9);
    EXPECT_NEAR(slide.slides.back(), 0.4, 1e-9);  // ... so its partner is that end, s = 19.6
}

TEST(TextureSlide, AShiftInSIsTheSlide) {
    SlideStats slide = texture_slide(dump_of({line("silhouette", 0, 0, 0, 1, 30)}),
                                     dump_of({line("silhouette", 0, 0, 0, 1, 30, 1, 1.5)}));
    EXPECT_EQ(slide.matched(), 30);
    EXPECT_NEAR(slide.median(), 1.5, 1e-9);
    EXPECT_NEAR(slide.p90(), 1.5, 1e-9);
}

TEST(TextureSlide, AStrokeListedTheOtherWayRoundWithTheSameSDoesNotSlide) {
    Stroke forward = line("outline", 5, 5, 0.6, 0.8, 25, 1, 100);
    Stroke backward = forward;
    std::reverse(backward.points.begin(), backward.points.end());  // s now falls along the chain
    SlideStats slide = texture_slide(dump_of({forward}), dump_of({backward}));
    EXPECT_EQ(slide.matched(), 25);
    EXPECT_NEAR(slide.p90(), 0, 1e-9);
}

TEST(TextureSlide, HiddenPointsAreNotMatchedNorMatchedTo) {
    // The line x = 0..20 (1 px apart) on y = 0, all visible, then with points 11..20 hidden:
    // visible segments end at x = 10. Points 0..10 match at distance 0 (slide 0); 11 and 12 lie
    // 1 and 2 px from that end (within 2 px: slides 1 and 2); 13..20 are unmatched.
    Stroke all = line("shadow", 0, 0, 1, 0, 21);
    Stroke half = all;
    for (int i = 11; i <= 20; ++i) half.points[size_t(i)].visible = false;
    SlideStats forward = texture_slide(dump_of({all}), dump_of({half}));
    EXPECT_EQ(forward.matched(), 13);
    EXPECT_EQ(forward.unmatched, 8);
    EXPECT_NEAR(*std::max_element(forward.slides.begin(), forward.slides.end()), 2, 1e-9);
    // The other way, only the 11 visible points are looked for, and all find themselves.
    SlideStats back = texture_slide(dump_of({half}), dump_of({all}));
    EXPECT_EQ(back.matched(), 11);
    EXPECT_EQ(back.unmatched, 0);
    EXPECT_NEAR(back.p90(), 0, 1e-9);
}

TEST(TextureSlide, ALoneVisiblePointIsMatchedToAsAPoint) {
    // Points 3 px apart, every other one hidden: no visible segment, two lone visible points,
    // each found 0.5 px away in the next frame with s 0.25 on.
    Stroke dots = line("outline", 0, 0, 1, 0, 4, 3);
    dots.points[1].visible = dots.points[3].visible = false;
    Stroke moved = line("outline", 0, 0.5, 1, 0, 4, 3, 0.25);
    moved.points[1].visible = moved.points[3].visible = false;
    SlideStats slide = texture_slide(dump_of({dots}), dump_of({moved}));
    EXPECT_EQ(slide.matched(), 2);
    EXPECT_EQ(slide.unmatched, 0);
    EXPECT_NEAR(slide.median(), 0.25, 1e-9);
    EXPECT_NEAR(slide.p90(), 0.25, 1e-9);
}

TEST(TextureSlide, PassesDoNotMatchEachOther) {
    SlideStats slide = texture_slide(dump_of({line("outline", 0, 0, 1, 0, 10)}), dump_of({line("shadow", 0, 0, 1, 0, 10)}));
    EXPECT_EQ(slide.matched(), 0);
    EXPECT_EQ(slide.unmatched, 10);
}

// A point `u` px round the boundary of the square [0, 10]^2, from (5, 0) (the middle of the
// bottom side) towards (10, 0): the corners are at u = 5, 15, 25, 35.
StrokePoint round_square(double u) {
    u = std::fmod(u, 40);
    if (u < 5) return {5 + u, 0, 0, true};
    if (u < 15) return {10, u - 5, 0, true};
    if (u < 25) return {10 - (u - 15), 10, 0, true};
    if (u < 35) return {0, 10 - (u - 25), 0, true};
    return {u - 35, 0, 0, true};
}

Stroke square_from(double first_u) {
    Stroke square{"outline", true, {}};
    for (int i = 0; i < 40; ++i) {
        StrokePoint p = round_square(first_u + i);
        p.s = first_u + i;  // arc length from u = 0: the chain's last point closes back to s = first_u
        square.points.push_back(p);
    }
    return square;
}

TEST(TextureSlide, SIsNotReadAcrossTheWrapOfAClosedChain) {
    // Frame f samples the square at u = 0, 1, ..., 39 (s = u); frame f+1 at u = 0.5, ..., 39.5
    // (s = u), so its closing segment runs from s = 39.5 back to s = 0.5 across u = 0. Every point
    // of f but u = 0 lies on a segment of f+1 (or 0.35 px inside a cut corner) where s is u: slide
    // 0. The point u = 0 lies on that closing segment, which gives no s; its nearest partners are
    // the segment's two ends, both 0.5 px away, s 0.5 and 39.5: the smaller slide, 0.5.
    SlideStats slide = texture_slide(dump_of({square_from(0)}), dump_of({square_from(0.5)}));
    EXPECT_EQ(slide.matched(), 40);
    EXPECT_EQ(slide.unmatched, 0);
    EXPECT_NEAR(*std::max_element(slide.slides.begin(), slide.slides.end()), 0.5, 1e-9);
    EXPECT_EQ(std::count_if(slide.slides.begin(), slide.slides.end(), [](double s) { return s > 1e-9; }), 1);
}

TEST(StrokeLifetime, ContinuesWhereAtLeastHalfIsCovered) {
    // Ten points 5 px apart (x = 0..45): a stroke of f+1 over x = 0..20 covers 5 of them (x = 25
    // is 5 px from its end), x = 0..15 only 4.
    StrokeDump now = dump_of({line("outline", 0, 0, 1, 0, 10, 5)});
    EXPECT_EQ(continuations(now, dump_of({line("outline", 0, 1, 1, 0, 5, 5)})), std::vector<int>{0});
    EXPECT_EQ(continuations(now, dump_of({line("outline", 0, 1, 1, 0, 4, 5)})), std::vector<int>{-1});
    // Of two candidates the one covering more; of two strokes wanting one, the one it covers more of.
    StrokeDump next = dump_of({line("outline", 0, 1, 1, 0, 5, 5), line("outline", 0, -1, 1, 0, 8, 5)});
    EXPECT_EQ(continuations(now, next), std::vector<int>{1});
    StrokeDump two = dump_of({line("outline", 0, 0, 1, 0, 6, 5), line("outline", 0, 0.5, 1, 0, 10, 5)});
    EXPECT_EQ(continuations(two, dump_of({line("outline", 0, 1, 1, 0, 10, 5)})), (std::vector<int>{-1, 0}));
    // Another pass never continues it.
    EXPECT_EQ(continuations(now, dump_of({line("shadow", 0, 0, 1, 0, 10, 5)})), std::vector<int>{-1});
}

TEST(StrokeLifetime, AStrokeThatDisappearsEndsAndOneThatAppearsIsBorn) {
    // Four frames: A (20 px) in all of them, B (10 px) in frames 0 and 1, C (5 px) from frame 2.
    // Lines: A 4 frames, B 2, C 2 (alive at the end: its frames so far). Median 2, mean 8/3.
    Stroke a = line("outline", 0, 0, 1, 0, 21);
    Stroke b = line("outline", 0, 50, 1, 0, 11);
    Stroke c = line("outline", 0, 90, 1, 0, 6);
    std::vector<StrokeDump> frames = {dump_of({a, b}), dump_of({b, a}), dump_of({a, c}), dump_of({c, a})};
    LifetimeStats life = stroke_lifetimes(frames);
    std::vector<double> lifetimes = life.lifetimes;
    std::sort(lifetimes.begin(), lifetimes.end());
    EXPECT_EQ(lifetimes, (std::vector<double>{2, 2, 4}));
    EXPECT_DOUBLE_EQ(life.median(), 2);
    EXPECT_DOUBLE_EQ(life.mean(), 8.0 / 3);
    // Per frame pair: B dies between frames 1 and 2 as C is born.
    EXPECT_EQ(life.dying_length, (std::vector<double>{0, 10, 0}));
    EXPECT_EQ(life.born_length, (std::vector<double>{0, 5, 0}));
    // A shadow stroke in the same places is another line: nothing of the outline's changes.
    EXPECT_EQ(stroke_lifetimes(frames, "outline").lifetimes.size(), 3u);
    EXPECT_TRUE(stroke_lifetimes(frames, "shadow").lifetimes.empty());
}

TEST(StrokeLifetime, AFullyHiddenChainIsNoStroke) {
    Stroke hidden = line("silhouette", 0, 0, 1, 0, 11);
    for (StrokePoint& p : hidden.points) p.visible = false;
    Stroke shown = line("silhouette", 0, 0, 1, 0, 11);
    // Shown in frame 0, hidden in 1, shown again in 2: two lines of one frame each, and 10 px
    // dying into the hidden frame and born out of it.
    LifetimeStats life = stroke_lifetimes({dump_of({shown}), dump_of({hidden}), dump_of({shown})});
    EXPECT_EQ(life.lifetimes, (std::vector<double>{1, 1}));
    EXPECT_EQ(life.dying_length, (std::vector<double>{10, 0}));
    EXPECT_EQ(life.born_length, (std::vector<double>{0, 10}));
}

TEST(InkLifetime, TheWeightedMedianIsTheSmallestValueHoldingHalfTheWeight) {
    EXPECT_DOUBLE_EQ(weighted_median({10, 1}, {50, 50}), 1);  // exactly half at 1: the smaller
    EXPECT_DOUBLE_EQ(weighted_median({10, 1}, {51, 49}), 10);
    EXPECT_DOUBLE_EQ(weighted_median({3, 1, 2}, {1, 1, 1}), 2);
    EXPECT_DOUBLE_EQ(weighted_median({0, 5}, {0, 1}), 5);  // a value of no weight is never the median
    EXPECT_TRUE(std::isnan(weighted_median({4, 2}, {0, 0})));
    EXPECT_TRUE(std::isnan(weighted_median({}, {})));
}

double sum_of(const std::vector<double>& values) {
    double sum = 0;
    for (double v : values) sum += v;
    return sum;
}

TEST(InkLifetime, CountsInkNotStrokes) {
    // Ten frames of one 100 px line (11 points 10 px apart) in all of them, and in each frame
    // five 10 px scraps (41 points 0.25 px apart) of one frame each, never where the last ones
    // were. Lines: one of 10 frames, 50 of 1: median 1, mean 60 / 51. Ink, per frame 100 px at
    // 10 and 50 px at 1: 1000 px of 1500 at 10, median 10, mean (10000 + 500) / 1500 = 7; nothing
    // lives 30 frames. Counted by samples (11 against 205 a frame) or each line's length once
    // (100 px against 500) the median would be 1; by the long line's age in each frame (1..10,
    // mean 5.5) the mean would be 4.
    std::vector<StrokeDump> frames;
    for (int f = 0; f < 10; ++f) {
        StrokeDump d = dump_of({line("outline", 0, 0, 1, 0, 11, 10)});
        for (int k = 0; k < 5; ++k) d.strokes.push_back(line("outline", 200 + 20 * f, 20 + 10 * k, 1, 0, 41, 0.25));
        frames.push_back(d);
    }
    LifetimeStats life = stroke_lifetimes(frames);
    EXPECT_EQ(life.lifetimes.size(), 51u);
    EXPECT_DOUBLE_EQ(life.median(), 1);
    EXPECT_DOUBLE_EQ(life.mean(), 60.0 / 51);
    EXPECT_EQ(life.ink_lifetimes.size(), 60u);  // six strokes a frame
    EXPECT_NEAR(sum_of(life.ink_lengths), 1500, 1e-9);
    EXPECT_DOUBLE_EQ(life.ink_median(), 10);
    EXPECT_NEAR(life.ink_mean(), 7, 1e-12);
    EXPECT_DOUBLE_EQ(life.ink_share(), 0);
    EXPECT_DOUBLE_EQ(life.ink_share(10), 1000.0 / 1500);
}

TEST(InkLifetime, HiddenInkAndLonePointsWeighNothingAndThirtyFramesIsLongLived) {
    // Thirty frames. A: 30 px (31 points), its last 10 points hidden in odd frames (the 20 px
    // left still cover 23 of its 31 points: it continues), so 15 * 30 + 15 * 20 = 750 px at 30
    // frames. B: 20 px in frames 0..28, 29 * 20 = 580 px at 29. Per frame a 5 px scrap of one
    // frame (150 px at 1) and two lone visible points (a stroke of one frame and no ink). 1480 px
    // in all: up to 29 frames 730, under half, so the ink median is 30; the mean is (150 + 580 *
    // 29 + 750 * 30) / 1480 = 39470 / 1480; at least 30 frames: A's 750 of 1480 (not B, not A's
    // hidden 150 px: with them 900 of 1630).
    std::vector<StrokeDump> frames;
    for (int f = 0; f < 30; ++f) {
        StrokeDump d;
        Stroke a = line("outline", 0, 0, 1, 0, 31);
        if (f % 2 == 1)
            for (int i = 21; i <= 30; ++i) a.points[size_t(i)].visible = false;
        d.strokes.push_back(a);
        if (f <= 28) d.strokes.push_back(line("outline", 0, 50, 1, 0, 21));
        d.strokes.push_back(line("outline", 100 + 10 * f, 100, 1, 0, 6));
        Stroke dots = line("outline", 100 + 10 * f, 150, 1, 0, 3, 3);
        dots.points[1].visible = false;
        d.strokes.push_back(dots);
        frames.push_back(d);
    }
    LifetimeStats life = stroke_lifetimes(frames);
    EXPECT_EQ(life.lifetimes.size(), 62u);
    EXPECT_DOUBLE_EQ(life.median(), 1);
    EXPECT_NEAR(sum_of(life.ink_lengths), 1480, 1e-9);
    EXPECT_DOUBLE_EQ(life.ink_median(), 30);
    EXPECT_NEAR(life.ink_mean(), 39470.0 / 1480, 1e-12);
    EXPECT_NEAR(life.ink_share(), 750.0 / 1480, 1e-12);
    EXPECT_NEAR(life.ink_share(29), 1330.0 / 1480, 1e-12);
    // No ink of a pass: no figure.
    LifetimeStats none = stroke_lifetimes(frames, "shadow");
    EXPECT_TRUE(std::isnan(none.ink_median()));
    EXPECT_TRUE(std::isnan(none.ink_mean()));
    EXPECT_TRUE(std::isnan(none.ink_share()));
}

TEST(ShortPieces, ChainsUnderTheLengthCountHiddenOrNot) {
    Stroke nine = line("outline", 0, 0, 1, 0, 10);  // 9 px
    Stroke ten = line("outline", 0, 5, 1, 0, 11);   // 10 px: not under 10
    Stroke hidden_nine = line("shadow", 0, 9, 0.6, 0.8, 4, 3);
    for (StrokePoint& p : hidden_nine.points) p.visible = false;
    Stroke open_triangle{"silhouette", false, {{0, 0, 0, true}, {3, 0, 3, true}, {3, 4, 7, true}}};  // 7 px
    Stroke closed_triangle = open_triangle;
    closed_triangle.closed = true;  // 12 px
    StrokeDump d = dump_of({nine, ten, hidden_nine, open_triangle, closed_triangle});
    EXPECT_EQ(count_short_pieces(d), 3);
    EXPECT_EQ(count_short_pieces(d, "outline"), 1);
    EXPECT_EQ(count_short_pieces(d, "silhouette"), 1);
    EXPECT_EQ(count_short_pieces(d, kAllPasses, 12.5), 5);
}

// ---- scripts/stroke_coherence.py against the C++ figures ----

std::string find_on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':'))
        if (!dir.empty() && file_exists(dir + "/" + name)) return dir + "/" + name;
    return "";
}

std::string script_path() { return std::string(INKFIN_TESTS_DIR) + "/../scripts/stroke_coherence.py"; }

// A small deterministic jitter in [-amount, amount], so the figures are not all round numbers.
class Jitter {
public:
    double operator()(double amount) {
        state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
        return amount * (double(state_ >> 11) / double(1ull << 53) * 2 - 1);
    }

private:
    uint64_t state_ = 15;
};

// Forty frames of three passes: an outline circle turning 1.2 px a frame while its s moves on
// by 3 px (with noise in place and s, and a stretch hidden every third frame), a shadow line
// sliding along itself by 0.4 px a frame with a growing stretch hidden, silhouette lines that
// come and go, and short scraps. Forty frames so that some lines live 30 frames or more (the
// ink share's threshold) and others not.
std::vector<StrokeDump> synthetic_sequence() {
    Jitter jitter;
    std::vector<StrokeDump> frames;
    const double pi = std::acos(-1.0);
    for (int f = 0; f < 40; ++f) {
        StrokeDump d;
        Stroke circle{"outline", true, {}};
        double radius = 40 + 0.2 * f, turn = 0.03 * f;
        for (int i = 0; i < 200; ++i) {
            double a = turn + 2 * pi * i / 200;
            double u = 2 * pi * i / 200 * radius + 3.0 * f;  // wraps back at the closing segment
            circle.points.push_back({100 + radius * std::cos(a) + jitter(0.1), 100 + radius * std::sin(a) + jitter(0.1),
                                     u + jitter(0.3), !(i > 150 && i < 170 && f % 3 == 0)});
        }
        d.strokes.push_back(circle);
        Stroke shadow = line("shadow", 20 + 0.4 * f, 170, 1, 0, 60, 1.1, 5 + jitter(0.2));
        for (int i = 0; i < 60; ++i) {
            shadow.points[size_t(i)].y += jitter(0.3);
            if (i > 20 && i < 20 + 3 * f) shadow.points[size_t(i)].visible = false;
        }
        d.strokes.push_back(shadow);
        if (f < 8) d.strokes.push_back(line("silhouette", 150, 20 + jitter(0.5), 0, 1, 30, 1, jitter(1)));
        if (f >= 4) d.strokes.push_back(line("silhouette", 160, 30, 0.6, 0.8, 12 + f, 1, 0));
        if (f % 2 == 0) d.strokes.push_back(line("shadow", 30, 20 + f, 1, 0, 5));          // 4 px
        if (f % 4 == 0) d.strokes.push_back(line("silhouette", 200, 200, 0, 1, 9, 1.2));  // 9.6 px
        // Alive in the last 30 frames: exactly the ink share's threshold.
        if (f >= 10) d.strokes.push_back(line("shadow", 120, 200 + jitter(0.2), 0.8, 0.6, 25, 1.3));
        // A line that shrinks to 9 then 8 points 1.5 px apart, 0.3 px off: of its 20 points the
        // 9-point line covers 10 (x <= 13.98), just half: it continues; the 8-point one 9: it ends.
        const int shrinking[4] = {20, 9, 20, 8};
        d.strokes.push_back(line("shadow", 50, 120 + 0.3 * (f % 2), 1, 0, shrinking[f % 4], 1.5, 2));
        // Two lines fully covered by the one that follows them (10 points each): a tie, which
        // the first in the file wins; the second is shorter, so it matters which one dies.
        if (f <= 6) d.strokes.push_back(line("silhouette", 100, 60, 1, 0, 10));
        if (f >= 4 && f <= 6) d.strokes.push_back(line("silhouette", 100, 60.6, 1, 0, 10, 0.9));
        if (f >= 7) d.strokes.push_back(line("silhouette", 100, 60.3, 1, 0, 10));
        // Every other point hidden: the visible ones are lone points, matched to as points.
        Stroke dots = line("outline", 20, 220 + 0.2 * f, 1, 0, 12, 3, 0.1 * f);
        for (size_t i = 1; i < dots.points.size(); i += 2) dots.points[i].visible = false;
        d.strokes.push_back(dots);
        frames.push_back(d);
    }
    return frames;
}

double mean_of(const std::vector<double>& values) {
    double sum = 0;
    for (double v : values) sum += v;
    return sum / double(values.size());
}

void expect_same(const nlohmann::json& value, double expected, const std::string& what) {
    ASSERT_TRUE(value.is_number()) << what << ": " << value.dump();
    EXPECT_NEAR(value.get<double>(), expected, 1e-9 * std::max(1.0, std::abs(expected))) << what;
}

// The script's --json figures of `frames`, written as files for it; null when it fails.
nlohmann::json script_figures(const std::string& python, const std::vector<StrokeDump>& frames) {
    std::string dir = fresh_dir("stroke_coherence");
    for (size_t f = 0; f < frames.size(); ++f) {
        char name[64];
        std::snprintf(name, sizeof name, "/frame_%03zu.strokes", f);
        write_file(dir + name, format_stroke_dump(frames[f]));
    }
    CommandResult r = run_command({python, script_path(), "--pattern", dir + "/frame_%03d.strokes", "--count",
                                   std::to_string(frames.size()), "--json", dir + "/figures.json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    if (r.exit_code != 0) return nullptr;
    return nlohmann::json::parse(read_file(dir + "/figures.json"));
}

TEST(StrokeCoherenceScript, AgreesWithTheCppFigures) {
    std::string python = find_on_path("python3");
    if (python.empty()) GTEST_SKIP() << "python3 is not on PATH";
    std::vector<StrokeDump> frames = synthetic_sequence();
    nlohmann::json figures = script_figures(python, frames);
    ASSERT_FALSE(figures.is_null());
    EXPECT_EQ(figures["frames"], 40);
    for (std::string pass : {"outline", "shadow", "silhouette", "all"}) {
        const std::string cpp_pass = pass == "all" ? kAllPasses : pass;
        const nlohmann::json& p = figures["passes"][pass];
        SlideStats slide = texture_slide(frames, cpp_pass);
        ASSERT_GT(slide.matched(), 0) << pass;
        EXPECT_EQ(p["slide"]["matched"], slide.matched()) << pass;
        EXPECT_EQ(p["slide"]["unmatched"], slide.unmatched) << pass;
        expect_same(p["slide"]["median"], slide.median(), pass + " slide median");
        expect_same(p["slide"]["p90"], slide.p90(), pass + " slide p90");
        LifetimeStats life = stroke_lifetimes(frames, cpp_pass);
        EXPECT_EQ(p["lifetime"]["strokes"], life.lifetimes.size()) << pass;
        expect_same(p["lifetime"]["median"], life.median(), pass + " lifetime median");
        expect_same(p["lifetime"]["mean"], life.mean(), pass + " lifetime mean");
        expect_same(p["lifetime"]["ink_median"], life.ink_median(), pass + " ink lifetime median");
        expect_same(p["lifetime"]["ink_mean"], life.ink_mean(), pass + " ink lifetime mean");
        expect_same(p["lifetime"]["ink_share_30"], life.ink_share(), pass + " ink share living 30 frames");
        // The sequence tells the ink figures from the stroke ones and has ink on both sides of 30 frames.
        if (pass == "all") {
            EXPECT_NE(life.ink_median(), life.median());
            EXPECT_GT(life.ink_share(), 0);
            EXPECT_LT(life.ink_share(), 1);
        }
        expect_same(p["born_length"]["mean"], mean_of(life.born_length), pass + " born mean");
        expect_same(p["dying_length"]["mean"], mean_of(life.dying_length), pass + " dying mean");
        expect_same(p["born_length"]["max"], *std::max_element(life.born_length.begin(), life.born_length.end()),
                    pass + " born max");
        expect_same(p["dying_length"]["max"], *std::max_element(life.dying_length.begin(), life.dying_length.end()),
                    pass + " dying max");
        int total = 0, most = 0;
        for (const StrokeDump& d : frames) {
            int n = count_short_pieces(d, cpp_pass);
            total += n;
            most = std::max(most, n);
        }
        EXPECT_EQ(p["short_pieces"]["total"], total) << pass;
        EXPECT_EQ(p["short_pieces"]["max_per_frame"], most) << pass;
    }
}

TEST(StrokeCoherenceScript, TheInkMedianOnExactlyHalfTheInkIsTheSmallerLifetime) {
    // Two frames: a 10 px line in both (20 px at 2 frames), and in each frame another 10 px line
    // of its own (20 px at 1 frame). Exactly half the ink lives 1 frame: the ink median is 1.
    // Jittered frames never land on an exact half; whole pixels add up exactly in both.
    std::string python = find_on_path("python3");
    if (python.empty()) GTEST_SKIP() << "python3 is not on PATH";
    std::vector<StrokeDump> frames = {dump_of({line("outline", 0, 0, 1, 0, 11), line("outline", 0, 20, 1, 0, 11)}),
                                      dump_of({line("outline", 0, 0, 1, 0, 11), line("outline", 0, 40, 1, 0, 11)})};
    nlohmann::json figures = script_figures(python, frames);
    ASSERT_FALSE(figures.is_null());
    LifetimeStats life = stroke_lifetimes(frames);
    EXPECT_DOUBLE_EQ(life.ink_median(), 1);
    expect_same(figures["passes"]["outline"]["lifetime"]["ink_median"], 1, "script's ink median");
    expect_same(figures["passes"]["outline"]["lifetime"]["ink_mean"], 1.5, "script's ink mean");
}

TEST(StrokeCoherenceScript, NamesTheFileAndLineOfABadLine) {
    std::string python = find_on_path("python3");
    if (python.empty()) GTEST_SKIP() << "python3 is not on PATH";
    std::string dir = fresh_dir("stroke_coherence_bad");
    write_file(dir + "/a.strokes", format_stroke_dump(dump_of({line("outline", 0, 0, 1, 0, 5)})));
    write_file(dir + "/b.strokes", "\n{\"pass\": \"outline\", \"closed\": false, \"points\": [[0, 0, 0]]}\n");
    CommandResult r = run_command({python, script_path(), dir + "/a.strokes", dir + "/b.strokes"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find(dir + "/b.strokes:2: point 0"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace inkfin_test
