// The previous frame's strokes, as the vote reads them: its records and a picture of which
// record drew each pixel (chain_ids.frag; 0 where none did).
layout(std430, binding = 8) readonly buffer PreviousStrokes {
    StrokeRecord previous[];
};
layout(binding = 1) uniform usampler2D u_previous_ids;
