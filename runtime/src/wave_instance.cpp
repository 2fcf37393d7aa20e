// WaveInstance: creation (validation, per-frame outline preparation, buffer sizing),
// time keeping and the serial / parallel drivers of the build stages.
#include "breakwave/wave_instance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "build_pool.hpp"
#include "wave_instance_impl.hpp"

namespace breakwave {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

Status validate_lod(const LodSettings& lod) {
  const auto bad = [](std::string m) { return Status(StatusCode::invalid_argument, std::move(m)); };
  if (!std::isfinite(lod.decimation_tolerance) || lod.decimation_tolerance < 0)
    return bad("lod.decimation_tolerance must be >= 0");
  if (!std::isfinite(lod.thinning_distance) || lod.thinning_distance < 0)
    return bad("lod.thinning_distance must be >= 0");
  const uint32_t t = lod.max_thinning;
  if (t < 1 || t > 64 || (t & (t - 1)))
    return bad("lod.max_thinning must be a power of two in [1, 64]");
  return {};
}

// A playback time or span: a number in [0, limit].
Status check_seconds(const char* what, double seconds, double limit) {
  if (std::isfinite(seconds) && seconds >= 0 && seconds <= limit) return {};
  return Status(
      StatusCode::invalid_argument,
      std::string(what) + ": seconds must be a number in [0, " + std::to_string(limit) + "]");
}

Status validate(const WaveSettings& s) {
  const auto bad = [](std::string m) { return Status(StatusCode::invalid_argument, std::move(m)); };
  if (s.lines < 1 || s.lines > 65536) return bad("lines must be in [1, 65536]");
  if (!std::isfinite(s.line_spacing) || !(s.line_spacing > 0))
    return bad("line_spacing must be > 0");
  if (!std::isfinite(s.world_scale) || !(s.world_scale > 0) || s.world_scale > 1e6)
    return bad("world_scale must be in (0, 1e6]");
  if (!std::isfinite(s.tick_hz) || !(s.tick_hz > 0) || s.tick_hz > 10000)
    return bad("tick_hz must be in (0, 10000]");
  if (!std::isfinite(s.ds) || s.ds < 0 || s.ds > 1e9)
    return bad("ds must be in [0, 1e9] (0 = real time)");
  if (Status st = validate_noise_settings(s.noise); !st.ok()) return st;
  if (Status st = validate_spray_settings(s.spray); !st.ok()) return st;
  if (!std::isfinite(s.smoothing.weight) || s.smoothing.weight < 0 || s.smoothing.weight > 1)
    return bad("smoothing.weight must be in [0, 1]");
  if (s.smoothing.passes > 16) return bad("smoothing.passes must be at most 16");
  if (Status st = validate_lod(s.lod); !st.ok()) return st;
  const FoamSettings& f = s.foam;
  if (!std::isfinite(f.lip_spread) || !(f.lip_spread > 0) || !std::isfinite(f.splash_radius) ||
      !(f.splash_radius > 0) || !std::isfinite(f.splash_full) || !(f.splash_full > 0))
    return bad("foam.lip_spread, foam.splash_radius and foam.splash_full must be > 0");
  return {};
}

}  // namespace

WaveSettings default_wave_settings() { return WaveSettings{}; }

WaveInstance::Impl::Impl() = default;
WaveInstance::Impl::~Impl() = default;
WaveInstance::WaveInstance() : impl_(std::make_unique<Impl>()) {}
WaveInstance::~WaveInstance() = default;

// Outlines of every stored frame: decimated, in world units, with bounding boxes and the foam
// of each kept vertex (found on the full outline, in asset units). Throws bad_alloc.
void WaveInstance::Impl::prepare_outlines(float decimation_tolerance) {
  const size_t F = asset->frame_count();
  points.clear();
  points_x.clear();
  points_y.clear();
  foam.clear();
  max_vertices = 0;
  std::vector<uint8_t> keep;
  std::vector<std::pair<uint32_t, uint32_t>> stack;
  std::vector<uint32_t> order;
  std::vector<float> vertex_foam;
  frame_offset.resize(F + 1);
  frame_box.resize(F);
  frame_monotone.resize(F);
  frame_clean_start.resize(F);
  frame_clean_end.resize(F);
  std::vector<float> suffix_min, prefix_max;
  for (size_t f = 0; f < F; ++f) {
    const FrameView frame = asset->frame(f);
    const std::span<const Vec2f> in = frame.outline;
    decimate_outline(in, decimation_tolerance, keep, stack);
    vertex_foam.assign(in.size(), 0.0f);
    if (settings.foam.enabled) outline_foam(in, frame.splash, settings.foam, order, vertex_foam);
    frame_offset[f] = uint32_t(points.size());
    Box2 box{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < in.size(); ++i) {
      if (!keep[i]) continue;
      const Vec2f p{in[i].x * scale, in[i].y * scale};
      points.push_back(p);
      points_x.push_back(p.x);
      points_y.push_back(p.y);
      foam.push_back(vertex_foam[i]);
      box = {std::min(box.x0, p.x), std::min(box.y0, p.y), std::max(box.x1, p.x),
             std::max(box.y1, p.y)};
    }
    if (in.empty()) box = {};
    frame_box[f] = box;
    bool monotone = true;
    for (size_t i = frame_offset[f] + 1; i < points.size(); ++i)
      monotone &= points[i].x >= points[i - 1].x;
    frame_monotone[f] = monotone;
    // Clean: every earlier vertex lies left of it and every later one right.
    const Vec2f* q = points.data() + frame_offset[f];
    const uint32_t count = uint32_t(points.size() - frame_offset[f]);
    suffix_min.resize(count + 1);
    suffix_min[count] = INFINITY;
    for (uint32_t i = count; i-- > 0;) suffix_min[i] = std::min(suffix_min[i + 1], q[i].x);
    uint32_t clean = 0;
    for (float prefix = -INFINITY;
         clean < count && prefix <= q[clean].x && q[clean].x <= suffix_min[clean + 1];)
      prefix = std::max(prefix, q[clean++].x);
    frame_clean_start[f] = clean;
    prefix_max.resize(count + 1);
    prefix_max[0] = -INFINITY;
    for (uint32_t i = 0; i < count; ++i) prefix_max[i + 1] = std::max(prefix_max[i], q[i].x);
    uint32_t tail = count;
    while (tail > 0 && prefix_max[tail - 1] <= q[tail - 1].x && q[tail - 1].x <= suffix_min[tail])
      --tail;
    frame_clean_end[f] = tail;
    max_vertices = std::max(max_vertices, points.size() - frame_offset[f]);
  }
  frame_offset[F] = uint32_t(points.size());
  // What placement, bounds and queries derive from the prepared outlines.
  loop_box = {INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (size_t f = 0; f < F; ++f) {
    const Box2& b = frame_box[f];
    if (frame_offset[f] == frame_offset[f + 1]) continue;  // an empty outline
    loop_box = {std::min(loop_box.x0, b.x0), std::min(loop_box.y0, b.y0),
                std::max(loop_box.x1, b.x1), std::max(loop_box.y1, b.y1)};
  }
  if (!(loop_box.x0 <= loop_box.x1)) loop_box = {};
  float longest_edge = 0;
  for (size_t f = 0; f < F; ++f)
    for (uint32_t i = frame_offset[f] + 1; i < frame_offset[f + 1]; ++i)
      longest_edge = std::max(
          longest_edge, std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y));
  smoothing_margin = settings.smoothing.weight * float(settings.smoothing.passes) * longest_edge;
  offshore_extent = std::max(std::abs(loop_box.x0), std::abs(loop_box.x1));
}

Result<WaveInstancePtr> WaveInstance::create(std::shared_ptr<const Asset> asset,
                                             const WaveSettings& settings) {
  if (!asset) return Status(StatusCode::invalid_argument, "create: asset is null");
  if (Status s = validate(settings); !s.ok()) return s;
  const AssetMetadata& meta = asset->metadata();
  const size_t F = asset->frame_count();
  if (F == 0) return Status(StatusCode::invalid_argument, "create: asset has no frames");
  if (F > UINT32_MAX / 2)
    return Status(StatusCode::invalid_argument, "create: asset has too many frames");
  if (!(meta.frame_interval > 0) || !std::isfinite(meta.frame_interval))
    return Status(StatusCode::invalid_argument, "create: asset frame_interval must be > 0");
  if (Status s = check_create_budget(*asset, settings); !s.ok()) return s;
  try {
    WaveInstancePtr inst(new WaveInstance());
    Impl& m = *inst->impl_;
    m.asset = std::move(asset);
    m.settings = settings;
    m.stages.passes = settings.smoothing.passes;
    m.scale = settings.world_scale;
    m.z_step = settings.line_spacing * settings.world_scale;
    m.tick_seconds = 1.0 / settings.tick_hz;
    const double time_scale = std::sqrt(double(settings.world_scale));  // Froude: t x sqrt(lambda)
    m.ds = settings.ds > 0 ? settings.ds : m.tick_seconds / (meta.frame_interval * time_scale);
    if (!std::isfinite(m.ds) || m.ds > 1e9)
      return Status(StatusCode::invalid_argument, "create: the real-time rate ds is out of range");

    LineSamplerSettings ls;
    ls.lines = settings.lines;
    ls.frames = uint32_t(F);
    ls.ds = m.ds;
    ls.dk = settings.dk;
    ls.noise = settings.noise;
    ls.seed = settings.seed;
    Result<LineSampler> sampler = LineSampler::create(ls);
    if (!sampler) return sampler.status();
    m.sampler = std::move(sampler).value();
    SpraySystem::Placement placement;
    placement.tick_seconds = m.tick_seconds;
    placement.time_scale = time_scale;
    placement.line_spacing = settings.line_spacing;
    Result<SpraySystem> spray =
        SpraySystem::create(settings.spray, *m.asset, settings.lines, settings.seed, placement);
    if (!spray) return spray.status();
    m.spray = std::move(spray).value();

    m.prepare_outlines(settings.lod.decimation_tolerance);
    // Decimation only drops vertices, so this is the asset's largest outline: lines x it is
    // the budget's line_vertices, which check_create_budget keeps within 32-bit indices.
    m.buffer_vertices = std::max(m.max_vertices, m.asset->max_outline_vertices());
    m.still_water = float(meta.still_water_level) * m.scale;
    m.frame_seconds = float(meta.frame_interval * time_scale);

    const size_t n = settings.lines, V = n * m.buffer_vertices;
    m.candidates.resize(n);
    m.pair_visible.resize(n);
    m.built.resize(n);
    m.vbase.resize(n + 1);
    m.strip_after.resize(n);
    m.strip_first.resize(n);
    m.tri_base.resize(n + 1);
    for (auto* v : {&m.px, &m.py, &m.qx, &m.qy}) v->resize(V);
    m.prev_of.resize(V);
    m.next_of.resize(V);
    m.prev_link.resize(n);
    m.next_link.resize(n);
    m.identity.resize(m.buffer_vertices);
    for (uint32_t i = 0; i < m.buffer_vertices; ++i) m.identity[i] = i;
    m.sprite_count.resize(n);
    m.sprite_base.resize(n);
    m.sprite_from.resize(n);
    m.sprite_thrown.resize(n);
    m.sprite_scratch.resize(settings.spray.enabled
                                ? spray_scratch_sprites(settings.spray.max_sprites, settings.lines)
                                : 0);
    m.serial.impl_->reserve(m.buffer_vertices);
    m.init_placement();
    m.init_queries();
    return inst;
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory,
                  "create: out of memory (lines x outline vertices too large?)");
  }
}

Status WaveInstance::advance(double seconds) {
  Impl& m = *impl_;
  const double limit = double(kMaxTick) * m.tick_seconds;
  if (Status st = check_seconds("advance", seconds, limit); !st.ok()) return st;
  const auto t0 = Clock::now();
  // Integer ticks plus a remainder below one tick: no float accumulates over hours. The
  // 1e-9 absorbs the round-off of seconds * tick_hz for steps that are whole ticks.
  const double remainder = m.remainder + seconds;
  const double whole = std::floor(remainder * m.settings.tick_hz + 1e-9);
  if (double(m.sampler.tick()) + whole > double(kMaxTick))
    return Status(StatusCode::invalid_argument,
                  "advance: playback would pass the longest time, " + std::to_string(limit) + " s");
  m.remainder = std::max(0.0, remainder - whole * m.tick_seconds);
  m.sampler.step(uint64_t(whole));  // O(lines) however far
  m.last_advance_ms = ms_since(t0);
  return {};
}

Status WaveInstance::set_time(double seconds) {
  Impl& m = *impl_;
  const double limit = double(kMaxTick) * m.tick_seconds;
  if (Status st = check_seconds("set_time", seconds, limit); !st.ok()) return st;
  if (m.building) return Status(StatusCode::invalid_argument, "set_time: a build is in progress");
  const auto t0 = Clock::now();
  // The tick advance() reaches from 0 by steps that add up to `seconds` (the same rounding).
  const double whole = std::floor(seconds * m.settings.tick_hz + 1e-9);
  m.remainder = std::max(0.0, seconds - whole * m.tick_seconds);
  m.sampler.set_tick(uint64_t(whole));
  m.last_advance_ms = ms_since(t0);
  return {};
}

void WaveInstance::reset() {
  impl_->remainder = 0;
  impl_->sampler.set_tick(0);
}

Status WaveInstance::set_lod(const LodSettings& lod) {
  Impl& m = *impl_;
  if (Status s = validate_lod(lod); !s.ok()) return s;
  if (m.building) return Status(StatusCode::invalid_argument, "set_lod: a build is in progress");
  if (lod.decimation_tolerance != m.settings.lod.decimation_tolerance) {
    try {  // a one-off: the outlines of every stored frame again (buffers stay as sized)
      m.prepare_outlines(lod.decimation_tolerance);
      m.init_queries();  // the queries describe the surface build() outputs at this LOD
    } catch (const std::bad_alloc&) {
      return Status(StatusCode::out_of_memory, "set_lod: out of memory decimating the outlines");
    }
  }
  m.settings.lod = lod;
  return {};
}

void add_stage_time(BuildPhase phase, double ms, FrameStats& st) {
  switch (phase) {
    case BuildPhase::tiling:
      st.tiling_ms += ms;
      break;  // culling counts as tiling
    case BuildPhase::smoothing:
      st.smoothing_ms += ms;
      break;
    case BuildPhase::normals:
      st.normals_ms += ms;
      break;
    case BuildPhase::spray:
      st.spray_ms += ms;
      break;
  }
}

namespace {

void copy_times(const FrameStats& times, FrameStats& st) {
  st.tiling_ms = times.tiling_ms;
  st.smoothing_ms = times.smoothing_ms;
  st.normals_ms = times.normals_ms;
  st.spray_ms = times.spray_ms;
}

}  // namespace

Status WaveInstance::build(const View& view, FrameGeometry& out) {
  Impl& m = *impl_;
  auto t0 = Clock::now();
  Result<BuildPlan> plan = begin_build(view, out);
  if (!plan) return plan.status();
  const BuildPlan& p = plan.value();
  FrameStats times{};
  for (uint32_t s = 0; s < p.stage_count; ++s) {
    run_stage(s, 0, p.items[s], m.serial, out);
    const auto t1 = Clock::now();
    add_stage_time(p.phase[s], std::chrono::duration<double, std::milli>(t1 - t0).count(), times);
    t0 = t1;
  }
  Status st = end_build(out);
  copy_times(times, out.stats);
  return st;
}

Status WaveInstance::build_parallel(const View& view, FrameGeometry& out, uint32_t threads) {
  threads = std::clamp<uint32_t>(threads, 1, 64);
  if (threads == 1) return build(view, out);
  Impl& m = *impl_;
  if (!m.pool || m.pool->requested() != threads) {
    m.pool.reset();  // joins the old threads first
    try {
      m.pool = std::make_unique<BuildPool>(threads);
      m.pool_workers.clear();
      for (uint32_t i = 0; i < m.pool->threads(); ++i) m.pool_workers.push_back(make_worker());
    } catch (const std::bad_alloc&) {
      m.pool.reset();
      return Status(StatusCode::out_of_memory,
                    "build_parallel: out of memory starting the threads");
    }
  }
  const auto t0 = Clock::now();
  Result<BuildPlan> plan = begin_build(view, out);
  if (!plan) return plan.status();
  FrameStats times{};
  times.tiling_ms = ms_since(t0);  // culling counts as tiling
  // The pool's threads run this build's stages, each with its own worker.
  struct Job final : StageJob {
    WaveInstance& instance;
    std::vector<BuildWorker>& workers;
    const BuildPlan& plan;
    FrameGeometry& out;
    FrameStats& times;
    Job(WaveInstance& i, std::vector<BuildWorker>& w, const BuildPlan& p, FrameGeometry& o,
        FrameStats& t)
        : instance(i), workers(w), plan(p), out(o), times(t) {}
    void run(uint32_t stage, uint32_t begin, uint32_t end, uint32_t thread) override {
      instance.run_stage(stage, begin, end, workers[thread], out);
    }
    void stage_done(uint32_t stage, double ms) override {
      add_stage_time(plan.phase[stage], ms, times);
    }
  } job(*this, m.pool_workers, plan.value(), out, times);
  m.pool->run({plan.value().items.data(), plan.value().stage_count}, job);
  Status st = end_build(out);
  copy_times(times, out.stats);  // wall time of each phase across all threads
  return st;
}

FrameCounts WaveInstance::output_bounds(const Asset& asset, const WaveSettings& s) {
  const size_t n = s.lines, v = asset.max_outline_vertices();
  return {n * v, 3 * (n > 1 ? n - 1 : 0) * 2 * (v ? v - 1 : 0),
          s.spray.enabled ? size_t(s.spray.max_sprites) : 0};
}

FrameCounts WaveInstance::output_bounds() const {
  const Impl& m = *impl_;
  const size_t n = m.settings.lines, v = m.buffer_vertices;  // holds at any set_lod
  return {n * v, 3 * (n > 1 ? n - 1 : 0) * 2 * (v ? v - 1 : 0),
          m.settings.spray.enabled ? size_t(m.settings.spray.max_sprites) : 0};
}

Status WaveInstance::build_into(const View& view, const FrameSpans& out, FrameCounts& written,
                                FrameStats* stats) {
  Impl& m = *impl_;
  const FrameCounts most = output_bounds();
  const auto check = [](const char* name, size_t have, size_t need) {
    if (have >= need) return Status();
    return Status(StatusCode::invalid_argument,
                  std::string("build_into: ") + name + " holds " + std::to_string(have) +
                      ", the bound (output_bounds) is " + std::to_string(need));
  };
  for (const Status& s :
       {check("vertices", out.vertices.size(), most.vertices),
        check("indices", out.indices.size(), most.indices),
        check("sprites", out.sprites.size(), most.sprites),
        check("velocities", out.velocities.empty() ? most.vertices : out.velocities.size(),
              most.vertices)})
    if (!s.ok()) return s;
  m.spans = &out;
  const Status st = build(view, m.span_sprites);
  m.spans = nullptr;
  if (!st.ok()) return st;
  const FrameGeometry& g = m.span_sprites;
  std::copy(g.sprites.begin(), g.sprites.end(), out.sprites.begin());
  written = {g.stats.vertices, size_t(3) * g.stats.triangles, g.sprites.size()};
  if (stats) *stats = g.stats;
  return {};
}

BuildWorker WaveInstance::make_worker() const {
  BuildWorker w;
  w.impl_->reserve(impl_->buffer_vertices);
  return w;
}

const WaveSettings& WaveInstance::settings() const { return impl_->settings; }
uint64_t WaveInstance::ticks() const { return impl_->sampler.tick(); }
double WaveInstance::time_seconds() const {
  return double(impl_->sampler.tick()) * impl_->tick_seconds + impl_->remainder;
}
double WaveInstance::base_rate() const { return impl_->ds; }
uint32_t WaveInstance::line_frame(uint32_t line) const {
  return line < impl_->settings.lines ? impl_->sampler.frame(line) : 0;
}
const SpraySystem& WaveInstance::spray() const { return impl_->spray; }

}  // namespace breakwave
