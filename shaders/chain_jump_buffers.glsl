// The two buffers list ranking alternates between: each round reads one and writes the other,
// so no invocation reads a step another has half written.
layout(std430, binding = 4) readonly buffer JumpFrom {
    ChainJump jump_from[];
};
layout(std430, binding = 5) writeonly buffer JumpTo {
    ChainJump jump_to[];
};
