#version 450 core
// 1 where the model covers the pixel; the mask is cleared to 0.

layout(location = 0) out float out_covered;

void main() { out_covered = 1.0; }
