// How steady strokes are from frame to frame (issue 15): texture slide, stroke lifetime (by line
// and by ink), short pieces, measured on --dump-strokes files (stroke_dump.h). The definitions
// are those of scripts/stroke_coherence.py (its docstring and README.md, "Measuring stroke coherence");
// this is a second implementation of them, written apart from the script, so that a test can
// hold the two against each other.
//
//   visible segment  two consecutive points of a chain (for a closed chain of 2 or more points
//                    also the last and the first), both visible.
//   matchable piece  a visible segment, s linear along it, except a closed chain's closing
//                    segment where s wraps (|s_first - s_last| > 2 * its length + 1 px); and a
//                    visible point that ends no matchable segment, as a piece of length 0.
//   stroke           a chain with at least one visible point.
#pragma once

#include <string>
#include <vector>

#include "stroke_dump.h"

namespace inkfin_test {

// A pass argument that takes every pass (matching still pairs only strokes of the same pass).
inline const std::string kAllPasses;

// The sum of the pixel lengths of all the chain's segments, a closed chain's closing one included.
double chain_length(const Stroke& stroke);
// The same over its visible segments only.
double visible_length(const Stroke& stroke);

// The value at position q * (n - 1) of the sorted values, linear between neighbours; NaN when empty.
double quantile(std::vector<double> values, double q);
// The smallest of the values whose weight, with the weights of all smaller values, is at least half
// of all the weight (no interpolation: always one of the values); NaN when the weights sum to 0.
double weighted_median(const std::vector<double>& values, const std::vector<double>& weights);

struct SlideStats {
    // |s(q) - s(p)| for every visible point p matched to the nearest point q of a matchable
    // piece of the same pass in the next frame within the radius (a tie in distance: the
    // smaller slide).
    std::vector<double> slides;
    long unmatched = 0;  // visible points with no such q
    long matched() const { return long(slides.size()); }
    double median() const { return quantile(slides, 0.5); }
    double p90() const { return quantile(slides, 0.9); }
};

// The visible points of `now` against the matchable pieces of `next`.
SlideStats texture_slide(const StrokeDump& now, const StrokeDump& next, const std::string& pass = kAllPasses,
                         double radius = 2.0);
// Every frame against the one after it, all pairs pooled.
SlideStats texture_slide(const std::vector<StrokeDump>& frames, const std::string& pass = kAllPasses,
                         double radius = 2.0);

// For each stroke of `now` (an index into now.strokes), the index in next.strokes of the stroke
// it continues as, or -1. A stroke T of the same pass covers a visible point of S when a
// matchable piece of T lies within the radius; S picks the T covering most of its visible
// points (a tie: the first in the file) when that is at least half of them; of several strokes
// picking one T, the one with most covered points keeps it (a tie: the first in the file).
// Fully hidden chains neither continue nor are continued.
std::vector<int> continuations(const StrokeDump& now, const StrokeDump& next, double radius = 2.0);

// Lines of continuations living at least this many frames are the long-lived ones whose share
// of the ink is reported (the script's "ink_share_30").
inline constexpr double kLongLivedFrames = 30;

struct LifetimeStats {
    // Per line of continuations, the frames it spans; lines alive in the first frame count from
    // it and lines alive in the last count their frames so far.
    std::vector<double> lifetimes;
    // Per frame pair (f, f+1), the summed visible length of the strokes of f+1 that continue
    // none of f, and of the strokes of f that none of f+1 continues.
    std::vector<double> born_length, dying_length;
    // The ink each lifetime draws: per frame and stroke, the lifetime of the stroke's whole line
    // (not its age in that frame) and the stroke's visible length in that frame. A visible point
    // thus weighs half of each visible segment it ends, so a pixel of ink counts once whatever
    // the sample spacing, and a lone visible point weighs nothing.
    std::vector<double> ink_lifetimes, ink_lengths;
    double median() const { return quantile(lifetimes, 0.5); }
    double mean() const;
    // The ink-weighted median (weighted_median) and mean of the lifetimes, and the share (0 to 1)
    // of the ink whose line lives at least `frames` frames; NaN with no visible length.
    double ink_median() const { return weighted_median(ink_lifetimes, ink_lengths); }
    double ink_mean() const;
    double ink_share(double frames = kLongLivedFrames) const;
};

LifetimeStats stroke_lifetimes(const std::vector<StrokeDump>& frames, const std::string& pass = kAllPasses,
                               double radius = 2.0);

// Chains of `pass` (hidden ones too) whose chain length is under `under` pixels.
int count_short_pieces(const StrokeDump& dump, const std::string& pass = kAllPasses, double under = 10.0);

}  // namespace inkfin_test
