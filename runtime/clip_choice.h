// Which clip of an animated file a run draws: --clip's name or number against the file's clips
// (once the file is open), and the defaults (the window plays clip 0; headless draws the rest
// pose unless --time or --frames ask for a clip). A still file has no clip to give.
#pragma once

#include <string>

#include "inkfin/render.h"
#include "options.h"

namespace inkfin {

// InkSettings::clip for `options` on `model`: -1 (the rest pose) or a clip's index. Throws
// Failure kExitUsage naming the file: a clip it does not have (the message lists its clips), or
// --clip, --time or --frames on a file without animation.
int choose_clip(const Options& options, const ModelInfo& model, const std::string& path);

// The time of clip frame `index` (--frames): from `start`, 1 / fps apart, wrapped into the
// clip's duration (a walk loops); a clip of no duration stays at its one pose.
double clip_frame_time(double start, int index, double fps, double duration);

}  // namespace inkfin
