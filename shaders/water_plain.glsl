// Put between version330.glsl and the rest of water.frag.glsl for the wave's plain triangles:
// those with no foam and seaward of any swash film (WaterPass::upload sorts them out). On
// llvmpipe a branch costs both sides, so the foam and swash terms, zero there, are left out.
#define BREAKWAVE_PLAIN_WATER 1
