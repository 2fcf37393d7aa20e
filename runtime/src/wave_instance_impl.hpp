// WaveInstance internals shared by its source files (not installed).
#pragma once

#include <algorithm>
#include <vector>

#include "breakwave/wave_instance.hpp"
#include "line_sampler.hpp"
#include "spray.hpp"
#include "tiling.hpp"

namespace breakwave {

struct BuildWorker::Impl {
  TilingScratch tiling;
  std::vector<CrossEdge> edges;     // the tiling edges of the strip being tiled
  std::vector<float> line_scratch;  // 5 x max_vertices: one line's smoothing / normal terms
  // Strips already tiled by this worker in this build, by (frame a, frame b): the tiling
  // depends only on the two stored frames, and neighbouring lines often repeat a pair.
  struct CachedStrip {
    uint64_t build = 0;  // build number it belongs to (0 = empty)
    uint32_t frame_a = 0, frame_b = 0, strip = 0;
  };
  std::vector<CachedStrip> strip_cache;
  void reserve(size_t max_vertices);
};

class BuildPool;

struct Box2 {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Where line k lies in the world: its flume x = 0 at world (ox, y, oz), flume x along the unit
// (nx, 0, nz); bend is the coast's signed curvature there [1/m] (> 0: bending towards +x,
// where the lines converge).
struct LineFrame {
  float ox = 0, oz = 0, nx = 1, nz = 0, bend = 0;
  float world_x(float x) const { return ox + x * nx; }  // of flume x on this line
  float world_z(float x) const { return oz + x * nz; }
};

// Stage numbering of a build (see BuildPlan): fixed stages around the smoothing passes.
struct StageLayout {
  uint32_t passes = 1;
  uint32_t tiling() const { return 0; }
  uint32_t smoothing(uint32_t pass) const { return 1 + pass; }
  uint32_t normals() const { return 1 + passes; }
  uint32_t spray_update() const { return 2 + passes; }
  uint32_t spray_plan() const { return 3 + passes; }
  uint32_t spray_emit() const { return 4 + passes; }
  uint32_t count() const { return 5 + passes; }
};

// x and y of one line's vertices at one smoothing level.
struct LineXY {
  const float* x;
  const float* y;
};

struct WaveInstance::Impl {
  std::shared_ptr<const Asset> asset;
  WaveSettings settings;
  LineSampler sampler;
  SpraySystem spray;
  StageLayout stages;
  double tick_seconds = 1.0 / 60, remainder = 0, ds = 0;
  double last_advance_ms = 0;
  float scale = 1, z_step = 0.02f;

  // Outlines of every stored frame, scaled to world units and decimated once at create; x and
  // y also apart (what smoothing and normals read) and each vertex's foam factor.
  std::vector<Vec2f> points;
  std::vector<float> points_x, points_y, foam;
  std::vector<uint32_t> frame_offset;  // frame f: points[frame_offset[f] .. frame_offset[f+1])
  std::vector<Box2> frame_box;
  std::vector<uint8_t> frame_monotone;  // the outline never runs backwards in x (no lip)
  // Vertices before the first one that is not clean (a vertical line through it meets the
  // outline elsewhere too; see tiling.hpp): the leading run the merge may tile.
  std::vector<uint32_t> frame_clean_start;
  std::vector<uint32_t> frame_clean_end;  // first vertex of the trailing run of clean vertices
  size_t max_vertices = 0;                // the most vertices of any prepared (decimated) outline
  size_t buffer_vertices = 0;      // per-line buffer size: the undecimated maximum, so set_lod
                                   //   never outgrows the buffers sized at create
  std::vector<uint32_t> identity;  // 0, 1, 2, ...: the links between two copies of one frame

  // Placement (placement.cpp): each line's LineFrame. `placed` is false for the identity,
  // which writes the flume frame unchanged (bit for bit).
  WavePlacement placement;
  bool placed = false, straight = true;
  float world_y = 0, heading_cos = 1, heading_sin = 0;
  std::vector<LineFrame> line_world;
  // Along a coast, which lines cross each cell of a coarse world grid over the wave: queries
  // search only those (coast_cell[iz * cells_x + ix] = first, last line, one either side added).
  std::vector<std::array<uint32_t, 2>> coast_cell;
  uint32_t cells_x = 0, cells_z = 0;
  float cell_x0 = 0, cell_z0 = 0, cell_inv = 1;
  void index_coast_cells();
  float still_water = 0;       // flume y of still water [m, world units]
  float offshore_extent = 0;   // largest |x| of any outline [m, world units]
  Box2 loop_box;               // every outline of the loop (flume frame, world units)
  float smoothing_margin = 0;  // how far past the outlines' box smoothing may move a vertex

  // Water queries (water_queries.cpp): each stored frame's top surface height resampled on
  // one x grid, heights[f * grid_n + j] at x = grid_x0 + j * grid_dx.
  std::vector<float> heights;
  uint32_t grid_n = 0;
  float grid_x0 = 0, grid_dx = 1, grid_inv_dx = 1;
  float frame_seconds = 1;  // a stored frame's playback duration [s]: interval x sqrt(lambda)
  // One query at world (x, z): `what` = 1 height, 2 and the normal, 3 and the velocity.
  WaterSample evaluate(float x, float z, int what) const;

  // Per-build state, sized at create.
  std::vector<uint32_t> candidates;   // lines after thinning
  std::vector<uint8_t> pair_visible;  // candidate pair j .. j+1 in view
  std::vector<uint32_t> built;        // built lines, ascending
  std::vector<uint32_t> vbase;        // first vertex of each built line (+ total)
  std::vector<int32_t> strip_after;   // strip between built b and b + 1, or -1
  std::vector<uint32_t> strip_first;  // built index of each strip's first line
  std::vector<uint32_t> tri_base;
  std::vector<float> px, py, qx, qy;  // smoothed positions, double-buffered across passes
  // Each vertex's nearest tiling neighbour on the previous / next built line, as an index into
  // that line's vertices, found once per build from the unsmoothed outlines. prev_link[b] and
  // next_link[b] point at built line b's links (its own part of prev_of / next_of, a cached
  // strip's, or `identity`), nullptr where b has no built neighbour on that side.
  std::vector<uint32_t> prev_of, next_of;
  std::vector<const uint32_t*> prev_link, next_link;
  // Each built line's sprites: how many, where in the output, where in the scratch (which
  // holds spray_scratch_sprites: every built line's SprayBudget slot).
  std::vector<uint32_t> sprite_count, sprite_base, sprite_from;
  std::vector<uint32_t> sprite_thrown;  // a line's sprites before the cap's share (plan)
  std::vector<SpraySprite> sprite_scratch;
  uint32_t built_count = 0, strip_count = 0, sprite_total = 0;
  // Where the stages write vertices and indices: `out`'s vectors, or build_into's spans (then
  // `out` is span_sprites, which only collects the sprites).
  SurfaceVertex* out_vertices = nullptr;
  uint32_t* out_indices = nullptr;
  std::array<float, 3>* out_velocities = nullptr;  // build_into's, or nullptr
  const FrameSpans* spans = nullptr;               // during build_into
  FrameGeometry span_sprites;
  bool building = false;
  uint64_t build_number = 0;  // counts begin_build calls; keys the workers' strip caches
  BuildWorker serial;
  std::vector<BuildWorker> pool_workers;  // one per thread of `pool`; [0] is the caller's
  std::unique_ptr<BuildPool> pool;        // build_parallel's threads; last, so it is joined first

  Impl();
  ~Impl();

  std::span<const Vec2f> outline(uint32_t frame) const {
    return {points.data() + frame_offset[frame], frame_offset[frame + 1] - frame_offset[frame]};
  }
  std::span<const Vec2f> line_outline(uint32_t built_index) const {
    return outline(sampler.frame(built[built_index]));
  }
  uint32_t line_offset(uint32_t built_index) const {
    return frame_offset[sampler.frame(built[built_index])];
  }
  float line_z(uint32_t built_index) const { return float(built[built_index]) * z_step; }
  // The edge taper's weight of line k (crest ends) and of flume x on a frame starting at x0.
  float taper_z(uint32_t k) const;
  float taper_x(float x, float x0) const {
    const float d = placement.taper.offshore;
    if (!(d > 0)) return 1.0f;
    const float u = std::clamp((x - x0) / d, 0.0f, 1.0f);
    return u * u * (3.0f - 2.0f * u);  // smoothstep
  }
  bool tapered() const { return placement.taper.crest_ends > 0 || placement.taper.offshore > 0; }
  // Sets the identity placement and the per-line frames (create).
  void init_placement();
  // The world position of flume (x, y, z), between lines by linear interpolation of their frames.
  std::array<float, 3> to_world(float x, float y, float z) const;
  // The sprites of each built line from the flume into the world, by the line's frame (their
  // offset in z from the line along its tangent).
  void sprites_to_world(FrameGeometry& out) const;
  // The flume-frame box (world units) every smoothed vertex of the current frame lies in:
  // the union of every line's outline box (smoothing clamps into it), with still water when
  // the taper is on. surface_box holds it during a build.
  Box2 current_box() const;
  Box2 surface_box;
  // The world box of the flume box `g` spread over every line.
  WorldBox world_box(const Box2& g) const;
  void init_queries();
  // Built line b's positions after `level` smoothing passes: level 0 is the outline itself,
  // odd levels live in Q, even ones in P (pass p reads level p and writes level p + 1).
  LineXY level(uint32_t lvl, uint32_t b) const {
    if (lvl == 0) return {points_x.data() + line_offset(b), points_y.data() + line_offset(b)};
    return lvl % 2 ? LineXY{qx.data() + vbase[b], qy.data() + vbase[b]}
                   : LineXY{px.data() + vbase[b], py.data() + vbase[b]};
  }

  // Decimates, scales and boxes every stored frame's outline (create and set_lod).
  void prepare_outlines(float decimation_tolerance);
  // Thinning and frustum culling for `view` (culling.cpp): sets built, strip_after,
  // strip_first, built_count and strip_count.
  void choose_lines(const View& view);

  void stage_tiling(uint32_t begin, uint32_t end, BuildWorker::Impl& w);
  void link_nearest(uint32_t strip, const CrossEdge* edges, uint32_t count);
  void stage_smoothing(uint32_t pass, uint32_t begin, uint32_t end, BuildWorker::Impl& w);
  void stage_normals(uint32_t begin, uint32_t end, BuildWorker::Impl& w);
  // d/dt of the top of the water of stored frame f at flume x (to the next stored frame).
  float height_rate(uint32_t frame, float x) const;
  void stage_spray_update(uint32_t begin, uint32_t end);
  void stage_spray_plan(FrameGeometry& out);
  void stage_spray_emit(uint32_t begin, uint32_t end, FrameGeometry& out);
};

// Adds `ms` to the FrameStats time of `phase`.
void add_stage_time(BuildPhase phase, double ms, FrameStats& st);

// Foam of one stored frame's outline (asset units) into `foam` (one per vertex, in [0, 1]);
// `order` is scratch. See FoamSettings. Returns the work done (items and candidate visits):
// O((n + m) log(n + m)) for n vertices and m candidates, whatever their layout.
uint64_t outline_foam(std::span<const Vec2f> outline, std::span<const SplashParticle> splash,
                      const FoamSettings& s, std::vector<uint32_t>& order, std::span<float> foam);

// Douglas-Peucker: keeps the points of `in` needed to stay within `tolerance`; endpoints kept.
// Returns the point tests made: O(n log n) at most (see outline_lod.cpp).
uint64_t decimate_outline(std::span<const Vec2f> in, float tolerance, std::vector<uint8_t>& keep,
                          std::vector<std::pair<uint32_t, uint32_t>>& stack);

}  // namespace breakwave
