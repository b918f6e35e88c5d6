// One extracted segment of a surface stroke, as contour_extract.comp writes it and
// contour_stroke.vert reads it (std430), and as the C++ side reads it back
// (runtime/pass_contour.h includes this file too). Written in what GLSL and C++ share: vec4 and
// uvec4 members only, 16 bytes each, so both lay the struct out alike (64 bytes, no padding).
struct Segment {
    vec4 a;      // xyz: world position of the first crossing; w: its stroke parameter (radians)
    vec4 b;      // the second crossing
    uvec4 edges; // the crossed edges as vertex pairs (smaller first): a's, then b's; inside a
                 // triangle (lo, 0xffffffff)
    uvec4 info;  // x: bit 0 a, bit 1 b is a free end (on a boundary edge: the line stops there);
                 // yzw: a's and b's offsets from the flat mesh to the curved surface (6 halves;
                 // the stroke widens inward over that gap, so it meets the flat fill)
};
