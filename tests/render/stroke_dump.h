// inkview --dump-strokes files (issue 15) read back for the tests: one JSON object a line,
//   {"pass": "outline"|"shadow"|"silhouette", "closed": true|false, "points": [[x, y, s, v], ...]}
// x, y in pixels (origin top left, y down), s the brush parameter in pixels, v 1 visible, 0
// hidden; a closed chain lists its points once round. Only this format and nothing of the
// renderer, so the measures (stroke_metrics.h) judge the renderer from outside.
#pragma once

#include <string>
#include <vector>

namespace inkfin_test {

struct StrokePoint {
    double x = 0, y = 0, s = 0;
    bool visible = false;
};

struct Stroke {
    std::string pass;  // "outline", "shadow" or "silhouette"
    bool closed = false;
    std::vector<StrokePoint> points;
};

struct StrokeDump {
    std::vector<Stroke> strokes;
};

// The dump in `text`; blank lines are skipped. Throws std::runtime_error "NAME:LINE: what is
// wrong" on a line that is not JSON or not a chain of the format (`name` names the file).
StrokeDump parse_stroke_dump(const std::string& text, const std::string& name);
// The file at `path`; throws naming the path when it cannot be read or is malformed.
StrokeDump read_stroke_dump(const std::string& path);
// The dump as the format's text, every number exact (shortest round-trip form), so a test can
// hand synthetic frames to scripts/stroke_coherence.py.
std::string format_stroke_dump(const StrokeDump& dump);

}  // namespace inkfin_test
