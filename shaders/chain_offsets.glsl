// A node's offset: s minus its direction times its arc length, as its match asks for it. Needs
// the Nodes and Votes buffers.
// Where along its chain a node's match was taken: its start (chain_match.glsl).
float match_arc(uint n) {
    return nodes[n].rank.y;
}

// The offset node m's match asks for, when it saw s run in `direction`.
bool offset_of(uint m, float direction, out float offset) {
    offset = 0.0;
    if (m == kNone || votes[m].vote.y != direction) return false;
    offset = votes[m].vote.x - direction * match_arc(m);
    return true;
}

// How far a node's own offset may lie from its chain's and still be kept: a long stroke that
// stretches on the screen has offsets that drift along it; beyond this a node's match is taken
// for another stroke's (a seam where two strokes of the last frame joined), and it follows the
// chain instead, so seams heal.
float offset_tolerance(float chain_length) {
    return 2.0 + 0.02 * chain_length;
}
