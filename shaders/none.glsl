// Nothing: stands where an optional #define file (water_lean.glsl, water_plain.glsl) is not wanted.
