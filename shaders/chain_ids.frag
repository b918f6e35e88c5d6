#version 450 core
// See chain_ids.vert.
flat in uint v_record;
layout(location = 0) out uint out_record;

void main() {
    out_record = v_record;
}
