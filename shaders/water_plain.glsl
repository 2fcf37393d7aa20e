// Put between version330.glsl and the rest of water.frag.glsl for the wave's plain triangles:
// those with no foam and no thin film over the ground (WaterPass::upload sorts them out). On
// llvmpipe a branch costs both sides, so the foam and swash terms, zero there, are left out.
#define BREAKWAVE_NO_FOAM 1
#define BREAKWAVE_NO_SWASH 1
