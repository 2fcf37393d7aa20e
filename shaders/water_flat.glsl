// Put between version330.glsl and the rest of water.frag.glsl for the ocean's flat sheet.
#define BREAKWAVE_FLAT_WATER 1
