// Put between version330.glsl and the rest of water.frag.glsl for the wave's triangles with a
// thin film over the ground but no foam (WaterPass::upload): the foam term is left out.
#define BREAKWAVE_NO_FOAM 1
