#include "stroke_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <unordered_map>

namespace inkfin_test {
namespace {

double distance(const StrokePoint& a, const StrokePoint& b) { return std::hypot(b.x - a.x, b.y - a.y); }

// The segments of a chain as index pairs, a closed chain's closing segment last.
std::vector<std::pair<int, int>> segment_ends(const Stroke& stroke) {
    int n = int(stroke.points.size());
    std::vector<std::pair<int, int>> ends;
    for (int i = 0; i + 1 < n; ++i) ends.push_back({i, i + 1});
    if (stroke.closed && n >= 2) ends.push_back({n - 1, 0});
    return ends;
}

bool has_visible_point(const Stroke& stroke) {
    return std::any_of(stroke.points.begin(), stroke.points.end(), [](const StrokePoint& p) { return p.visible; });
}

bool takes(const std::string& pass, const Stroke& stroke) { return pass.empty() || stroke.pass == pass; }

// A stretch of a chain of the next frame that a point can be matched to; a and b equal for a
// lone visible point.
struct Piece {
    StrokePoint a, b;
    int stroke = 0;
    double left() const { return std::min(a.x, b.x); }
};

void add_matchable_pieces(const Stroke& stroke, int index, std::vector<Piece>& out) {
    std::vector<bool> ends_a_piece(stroke.points.size(), false);
    int last = int(stroke.points.size()) - 1;
    for (auto [i, j] : segment_ends(stroke)) {
        const StrokePoint& a = stroke.points[size_t(i)];
        const StrokePoint& b = stroke.points[size_t(j)];
        if (!a.visible || !b.visible) continue;
        bool closing = stroke.closed && i == last;
        // Where s wraps round a closed chain there is no s to read between the two points.
        if (closing && std::abs(b.s - a.s) > 2 * distance(a, b) + 1) continue;
        out.push_back({a, b, index});
        ends_a_piece[size_t(i)] = ends_a_piece[size_t(j)] = true;
    }
    for (size_t i = 0; i < stroke.points.size(); ++i)
        if (stroke.points[i].visible && !ends_a_piece[i]) out.push_back({stroke.points[i], stroke.points[i], index});
}

struct Hit {
    double distance = 0, s = 0;
    int stroke = 0;
};

// The matchable pieces of one pass of a frame in horizontal bands one radius high (a piece in
// every band its height reaches), each band sorted by the pieces' left ends: a query looks at
// its own band and the two beside it, and in each only at the pieces whose left end lies within
// the band's widest piece of the query's reach.
class PassPieces {
public:
    explicit PassPieces(double radius) : radius_(radius) {}
    void add(const Stroke& stroke, int index) {
        std::vector<Piece> pieces;
        add_matchable_pieces(stroke, index, pieces);
        for (const Piece& piece : pieces) {
            long low = band_of(std::min(piece.a.y, piece.b.y)), high = band_of(std::max(piece.a.y, piece.b.y));
            for (long band = low; band <= high; ++band) bands_[band].pieces.push_back(piece);
        }
    }
    void sort() {
        for (auto& entry : bands_) {
            Band& band = entry.second;
            std::sort(band.pieces.begin(), band.pieces.end(),
                      [](const Piece& p, const Piece& q) { return p.left() < q.left(); });
            for (const Piece& p : band.pieces) {
                band.lefts.push_back(p.left());
                band.widest = std::max(band.widest, std::abs(p.b.x - p.a.x));
            }
        }
    }
    // Every piece within the radius of p, with the distance and s of its nearest point (a piece
    // lying in several bands may come more than once).
    void near(const StrokePoint& p, std::vector<Hit>& hits) const {
        hits.clear();
        long middle = band_of(p.y);
        for (long b = middle - 1; b <= middle + 1; ++b) {
            auto found = bands_.find(b);
            if (found == bands_.end()) continue;
            const Band& band = found->second;
            auto from = std::lower_bound(band.lefts.begin(), band.lefts.end(), p.x - radius_ - band.widest);
            for (size_t k = size_t(from - band.lefts.begin()); k < band.pieces.size() && band.lefts[k] <= p.x + radius_; ++k)
                look_at(band.pieces[k], p, hits);
        }
    }

private:
    struct Band {
        std::vector<Piece> pieces;
        std::vector<double> lefts;
        double widest = 0;
    };
    long band_of(double y) const { return long(std::floor(y / radius_)); }
    void look_at(const Piece& piece, const StrokePoint& p, std::vector<Hit>& hits) const {
        double ux = piece.b.x - piece.a.x, uy = piece.b.y - piece.a.y;
        double along = ux * ux + uy * uy;
        double t = along > 0 ? std::clamp(((p.x - piece.a.x) * ux + (p.y - piece.a.y) * uy) / along, 0.0, 1.0) : 0.0;
        double d = std::hypot(p.x - (piece.a.x + t * ux), p.y - (piece.a.y + t * uy));
        if (d <= radius_) hits.push_back({d, piece.a.s + t * (piece.b.s - piece.a.s), piece.stroke});
    }
    double radius_;
    std::unordered_map<long, Band> bands_;
};

// A frame's pieces, pass by pass.
std::map<std::string, PassPieces> pieces_by_pass(const StrokeDump& frame, double radius) {
    std::map<std::string, PassPieces> passes;
    for (size_t i = 0; i < frame.strokes.size(); ++i)
        passes.try_emplace(frame.strokes[i].pass, radius).first->second.add(frame.strokes[i], int(i));
    for (auto& entry : passes) entry.second.sort();
    return passes;
}

const PassPieces* find_pass(const std::map<std::string, PassPieces>& passes, const std::string& name) {
    auto found = passes.find(name);
    return found == passes.end() ? nullptr : &found->second;
}

}  // namespace

double chain_length(const Stroke& stroke) {
    double length = 0;
    for (auto [i, j] : segment_ends(stroke)) length += distance(stroke.points[size_t(i)], stroke.points[size_t(j)]);
    return length;
}

double visible_length(const Stroke& stroke) {
    double length = 0;
    for (auto [i, j] : segment_ends(stroke)) {
        const StrokePoint& a = stroke.points[size_t(i)];
        const StrokePoint& b = stroke.points[size_t(j)];
        if (a.visible && b.visible) length += distance(a, b);
    }
    return length;
}

double quantile(std::vector<double> values, double q) {
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(values.begin(), values.end());
    double position = q * double(values.size() - 1);
    size_t below = size_t(std::floor(position));
    size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (values[above] - values[below]) * (position - double(below));
}

double weighted_median(const std::vector<double>& values, const std::vector<double>& weights) {
    std::vector<size_t> order(values.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
    double total = 0;
    for (double w : weights) total += w;
    if (!(total > 0)) return std::numeric_limits<double>::quiet_NaN();
    double below = 0;
    for (size_t i : order) {
        below += weights[i];
        if (below >= total / 2) return values[i];
    }
    return values[order.back()];  // only where rounding left the sum short of its own half
}

SlideStats texture_slide(const StrokeDump& now, const StrokeDump& next, const std::string& pass, double radius) {
    SlideStats stats;
    auto passes = pieces_by_pass(next, radius);
    std::vector<Hit> hits;
    for (const Stroke& stroke : now.strokes) {
        if (!takes(pass, stroke)) continue;
        const PassPieces* pieces = find_pass(passes, stroke.pass);
        for (const StrokePoint& p : stroke.points) {
            if (!p.visible) continue;
            hits.clear();
            if (pieces) pieces->near(p, hits);
            if (hits.empty()) {
                ++stats.unmatched;
                continue;
            }
            double best_distance = std::numeric_limits<double>::infinity(), best_slide = 0;
            for (const Hit& h : hits) {
                double slide = std::abs(h.s - p.s);
                if (h.distance < best_distance || (h.distance == best_distance && slide < best_slide)) {
                    best_distance = h.distance;
                    best_slide = slide;
                }
            }
            stats.slides.push_back(best_slide);
        }
    }
    return stats;
}

SlideStats texture_slide(const std::vector<StrokeDump>& frames, const std::string& pass, double radius) {
    SlideStats all;
    for (size_t f = 0; f + 1 < frames.size(); ++f) {
        SlideStats pair = texture_slide(frames[f], frames[f + 1], pass, radius);
        all.slides.insert(all.slides.end(), pair.slides.begin(), pair.slides.end());
        all.unmatched += pair.unmatched;
    }
    return all;
}

std::vector<int> continuations(const StrokeDump& now, const StrokeDump& next, double radius) {
    std::vector<int> continues(now.strokes.size(), -1);
    auto passes = pieces_by_pass(next, radius);
    // Per stroke of `next`, the stroke of `now` holding it so far and how many points it covers.
    std::map<int, std::pair<int, long>> holder;
    std::vector<Hit> hits;
    for (size_t i = 0; i < now.strokes.size(); ++i) {
        const Stroke& stroke = now.strokes[i];
        const PassPieces* pieces = find_pass(passes, stroke.pass);
        if (!pieces) continue;
        std::map<int, long> covered;  // stroke of `next` -> points of this stroke it covers
        long visible = 0;
        for (const StrokePoint& p : stroke.points) {
            if (!p.visible) continue;
            ++visible;
            pieces->near(p, hits);
            std::vector<int> strokes_here;
            for (const Hit& h : hits) strokes_here.push_back(h.stroke);
            std::sort(strokes_here.begin(), strokes_here.end());
            strokes_here.erase(std::unique(strokes_here.begin(), strokes_here.end()), strokes_here.end());
            for (int t : strokes_here) ++covered[t];
        }
        // The map runs in file order, so the first of equal counts wins.
        int target = -1;
        long most = 0;
        for (auto [t, count] : covered)
            if (count > most) target = t, most = count;
        if (target < 0 || 2 * most < visible) continue;
        auto held = holder.find(target);
        if (held == holder.end() || most > held->second.second) holder[target] = {int(i), most};
    }
    for (auto [target, held] : holder) continues[size_t(held.first)] = target;
    return continues;
}

double LifetimeStats::mean() const {
    if (lifetimes.empty()) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0;
    for (double l : lifetimes) sum += l;
    return sum / double(lifetimes.size());
}

double LifetimeStats::ink_mean() const {
    double ink = 0, weighted = 0;
    for (size_t i = 0; i < ink_lifetimes.size(); ++i) {
        ink += ink_lengths[i];
        weighted += ink_lengths[i] * ink_lifetimes[i];
    }
    return ink > 0 ? weighted / ink : std::numeric_limits<double>::quiet_NaN();
}

double LifetimeStats::ink_share(double frames) const {
    double ink = 0, long_lived = 0;
    for (size_t i = 0; i < ink_lifetimes.size(); ++i) {
        ink += ink_lengths[i];
        if (ink_lifetimes[i] >= frames) long_lived += ink_lengths[i];
    }
    return ink > 0 ? long_lived / ink : std::numeric_limits<double>::quiet_NaN();
}

LifetimeStats stroke_lifetimes(const std::vector<StrokeDump>& frames, const std::string& pass, double radius) {
    LifetimeStats stats;
    if (frames.empty()) return stats;
    auto counted = [&](const Stroke& stroke) { return takes(pass, stroke) && has_visible_point(stroke); };
    // Frames lived so far by the line each stroke of the current frame belongs to (0: not a stroke),
    // and which line that is: an index into `span`, each line's frames so far.
    std::vector<double> age;
    std::vector<size_t> line;
    std::vector<double> span;
    // Per frame and stroke, its line and visible length, turned into lifetimes once all lines are known.
    std::vector<std::pair<size_t, double>> drawn;
    auto start_line = [&](const Stroke& stroke) {
        span.push_back(1);
        drawn.push_back({span.size() - 1, visible_length(stroke)});
        return span.size() - 1;
    };
    for (const Stroke& stroke : frames[0].strokes) {
        age.push_back(counted(stroke) ? 1 : 0);
        line.push_back(counted(stroke) ? start_line(stroke) : 0);
    }
    for (size_t f = 0; f + 1 < frames.size(); ++f) {
        const StrokeDump& now = frames[f];
        const StrokeDump& next = frames[f + 1];
        std::vector<int> continues = continuations(now, next, radius);
        std::vector<double> next_age(next.strokes.size(), 0);
        std::vector<size_t> next_line(next.strokes.size(), 0);
        std::vector<bool> continued(next.strokes.size(), false);
        double dying = 0;
        for (size_t i = 0; i < now.strokes.size(); ++i) {
            if (age[i] == 0) continue;
            if (continues[i] < 0) {
                stats.lifetimes.push_back(age[i]);
                dying += visible_length(now.strokes[i]);
            } else {
                size_t j = size_t(continues[i]);
                next_age[j] = age[i] + 1;
                next_line[j] = line[i];
                span[line[i]] += 1;
                drawn.push_back({line[i], visible_length(next.strokes[j])});
                continued[j] = true;
            }
        }
        double born = 0;
        for (size_t j = 0; j < next.strokes.size(); ++j) {
            if (!counted(next.strokes[j]) || continued[j]) continue;
            next_age[j] = 1;
            next_line[j] = start_line(next.strokes[j]);
            born += visible_length(next.strokes[j]);
        }
        stats.born_length.push_back(born);
        stats.dying_length.push_back(dying);
        age = std::move(next_age);
        line = std::move(next_line);
    }
    for (double a : age)
        if (a > 0) stats.lifetimes.push_back(a);
    for (auto [l, length] : drawn) {
        stats.ink_lifetimes.push_back(span[l]);
        stats.ink_lengths.push_back(length);
    }
    return stats;
}

int count_short_pieces(const StrokeDump& dump, const std::string& pass, double under) {
    int count = 0;
    for (const Stroke& stroke : dump.strokes)
        if (takes(pass, stroke) && chain_length(stroke) < under) ++count;
    return count;
}

}  // namespace inkfin_test
