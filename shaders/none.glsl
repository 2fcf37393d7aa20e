// Nothing: stands where an optional #define file (water_lean.glsl, water_flat.glsl) is not wanted.
