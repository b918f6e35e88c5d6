// The uniform buffer binding points, the one definition both languages read: the shaders'
// *_block.glsl declare `layout(std140, binding = INKFIN_..._BLOCK)`, and runtime/uniform_blocks.h
// includes this file for each C++ block's kBinding. Plain #defines, as GLSL and C++ share them.
// Samplers and storage buffers have binding points of their own, not these.
#ifndef INKFIN_UNIFORM_BINDINGS_GLSL
#define INKFIN_UNIFORM_BINDINGS_GLSL

#define INKFIN_FRAME_BLOCK 0           // frame_block.glsl: the camera and the light, every pass
#define INKFIN_FILL_BLOCK 1            // fill_block.glsl
#define INKFIN_HATCH_BLOCK 2           // hatch_block.glsl
#define INKFIN_FIN_BLOCK 3             // fin_block.glsl: the outline, all three fin modes
#define INKFIN_PAPER_EXPAND_BLOCK 4    // paper_expand_block.glsl
#define INKFIN_CONTOUR_BLOCK 5         // contour_block.glsl: extraction and strokes
#define INKFIN_MARKS_BLOCK 6           // marks_block.glsl
#define INKFIN_BLEND_BLOCK 7           // blend_block.glsl: --simplify's normal blend
#define INKFIN_POSE_BLOCK 8            // pose_block.glsl: the animation's pose stage
#define INKFIN_OUTLINE_SEGMENTS_BLOCK 9  // outline_segments_block.glsl: the outline's segments and links
#define INKFIN_CHAIN_BLOCK 10          // chain_block.glsl: the chained strokes of every line pass

#endif
