// Stateless spray (paper sec. 4): thrown-spray sources per stored frame, births from a line's
// playback history, ballistic flight with drag. See spray.hpp.
#include "spray.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "random.hpp"

namespace breakwave {

namespace {

constexpr float kGravity = 9.81f;  // [m/s^2] asset units

// Height of the ground profile under x: the highest non-vertical segment spanning x, or
// -inf where none does.
float ground_under(std::span<const Vec2f> ground, float x) {
  float best = -std::numeric_limits<float>::infinity();
  for (size_t i = 0; i + 1 < ground.size(); ++i) {
    const Vec2f a = ground[i], b = ground[i + 1];
    const float lo = std::min(a.x, b.x), hi = std::max(a.x, b.x);
    if (!(hi > lo) || x < lo || x > hi) continue;
    best = std::max(best, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x));
  }
  return best;
}

// Three uniform numbers in [0, 1) from 21-bit fields of one hash (straight to float).
struct Uniform3 {
  float a, b, c;
};
Uniform3 uniform3(uint64_t h) {
  constexpr float kUnit = 0x1.0p-21f;
  return {float(uint32_t(h >> 43)) * kUnit, float(uint32_t(h >> 22) & 0x1fffffu) * kUnit,
          float(uint32_t(h >> 1) & 0x1fffffu) * kUnit};
}

// The latest age [s] at which h(a) = v reach(a) - y_fall(a) + h0 (the flight's height above
// a level, in double) is still >= 0, within [0, limit]; -1 when it never is. h is concave, or
// decreasing throughout, so {h >= 0} is an interval and its end lies past the apex.
double last_age_above(double v, double h0, double c, double limit) {
  const double g = kGravity;
  const bool drag = c > double(1e-4f);  // as flight() decides
  const auto h = [&](double a) {
    if (!drag) return h0 + v * a - 0.5 * g * a * a;
    const double reach = -std::expm1(-c * a) / c;
    return h0 + v * reach - g * (a - reach) / c;
  };
  const double apex =
      v <= 0 ? 0.0 : std::min(limit, drag ? std::log1p(c * v / g) / c : v / g);  // h' = 0
  if (h(apex) < 0) return -1;
  if (h(limit) >= 0) return limit;
  double lo = apex, hi = limit;  // h(lo) >= 0 > h(hi), h decreasing between
  for (int i = 0; i < 64; ++i) {
    const double mid = 0.5 * (lo + hi);
    (h(mid) >= 0 ? lo : hi) = mid;
  }
  return hi;
}

// One live sprite, asset units, relative to its line (z offset).
struct Sprite {
  float x, y, dz;
  float vx, vy, vz;
  float size, alpha;  // factors of settings.size and of the colour's alpha
};

}  // namespace

SpraySystem::Flight SpraySystem::flight(float age, float c) {
  if (!(c > 1e-4f)) return {age, 1, age, 0.5f * kGravity * age * age, kGravity * age};
  const float decay = std::exp(-c * age), reach = (1 - decay) / c;
  return {age, decay, reach, kGravity * (age - reach) / c, kGravity / c * (1 - decay)};
}

Status validate_spray_settings(const SpraySettings& s) {
  const auto bad = [](std::string m) { return Status(StatusCode::invalid_argument, std::move(m)); };
  const auto finite = [](float v) { return std::isfinite(v); };
  if (!finite(s.threshold_min) || !finite(s.threshold_max) || s.threshold_min < 0 ||
      s.threshold_max < s.threshold_min || s.threshold_max > 10)
    return bad("spray.threshold_min/max must satisfy 0 <= min <= max <= 10");
  if (!finite(s.sprites_per_speed) || s.sprites_per_speed < 0 || s.sprites_per_speed > 1000)
    return bad("spray.sprites_per_speed must be in [0, 1000]");
  if (s.max_sprites_per_particle < 1 || s.max_sprites_per_particle > 64)
    return bad("spray.max_sprites_per_particle must be in [1, 64]");
  if (!finite(s.lifespan_min) || !finite(s.lifespan_max) || !(s.lifespan_min > 0) ||
      s.lifespan_max < s.lifespan_min || s.lifespan_max > kMaxSprayLifespan)
    return bad("spray.lifespan_min/max must satisfy 0 < min <= max <= 10 s");
  if (!finite(s.size) || s.size < 0 || !finite(s.spread) || s.spread < 0)
    return bad("spray.size and spray.spread must be finite and >= 0");
  if (!finite(s.spread_speed) || s.spread_speed < 0 || s.spread_speed > 100)
    return bad("spray.spread_speed must be in [0, 100] m/s");
  if (!finite(s.drag) || s.drag < 0 || s.drag > 100)
    return bad("spray.drag must be in [0, 100] 1/s");
  if (!finite(s.min_speed) || s.min_speed < 0) return bad("spray.min_speed must be >= 0");
  if (!finite(s.min_clearance) || s.min_clearance < 0)
    return bad("spray.min_clearance must be >= 0");
  for (float c : s.spray_colour)
    if (!finite(c)) return bad("spray.spray_colour must be finite");
  if (s.max_sprites > (1u << 24)) return bad("spray.max_sprites must be at most 16777216");
  return {};
}

uint32_t spray_sprites_for_speed(const SpraySettings& s, float speed) {
  const double extra = std::floor(std::max(0.0f, speed) * double(s.sprites_per_speed));
  return uint32_t(std::min<double>(s.max_sprites_per_particle, 1.0 + std::min(extra, 1e6)));
}

float sprite_max_age(const SpraySettings& s, float y, float vy, float still_water) {
  // A sprite dies once below both its start height y0 and still water; with its kick, its
  // vertical speed is below vy + spread_speed and y0 below y + spread / 2. Below those bounds'
  // flight every sprite is dead: past the later of the two ends no sprite is alive.
  const double v = double(vy) + s.spread_speed, top = double(y) + 0.5 * double(s.spread);
  const double limit = s.lifespan_max;
  const double above_start = last_age_above(v, 0, s.drag, limit);
  const double above_water = last_age_above(v, top - still_water, s.drag, limit);
  const double last = std::max({0.0, above_start, above_water});
  // A margin for the float arithmetic of the flight (far under a tick: 1 % and 2 ms).
  return float(std::min(limit, last * 1.01 + 2e-3));
}

uint32_t spray_window_ticks(const SpraySettings& s, double time_scale, double tick_seconds) {
  return uint32_t(std::ceil(double(s.lifespan_max) * time_scale / tick_seconds));
}

Result<SpraySystem> SpraySystem::create(const SpraySettings& settings, const Asset& asset,
                                        uint32_t lines, uint64_t seed, const Placement& placement) {
  if (Status st = validate_spray_settings(settings); !st.ok()) return st;
  try {
    SpraySystem s;
    s.settings_ = settings;
    s.placement_ = placement;
    s.seed_ = seed;
    s.floor_y_ = float(asset.metadata().still_water_level);
    s.history_ticks_ = spray_window_ticks(settings, placement.time_scale, placement.tick_seconds);
    s.thresholds_.resize(lines);
    s.line_hash_.resize(lines);
    for (uint32_t k = 0; k < lines; ++k) {
      s.line_hash_[k] = detail::hash64_prefix(seed, k);
      const double u = detail::unit_double(detail::hash64(seed, k, 0x7468726573ull));  // "thres"
      s.thresholds_[k] =
          float(settings.threshold_min + u * (settings.threshold_max - settings.threshold_min));
    }
    // Thrown-spray sources of each stored frame that some line may see being born there, with
    // the n/n0 the same particle had in the frame before (the loop is seamless: frame 0
    // follows the last one).
    const size_t F = asset.frame_count();
    const float clearance = settings.min_clearance * float(asset.metadata().particle_spacing);
    s.first_.resize(F + 1);
    for (size_t f = 0; f < F; ++f) {
      s.first_[f] = uint32_t(s.sources_.size());
      if (!settings.enabled) continue;
      const std::span<const SplashParticle> now = asset.frame(f).splash;
      const std::span<const SplashParticle> before = asset.frame((f + F - 1) % F).splash;
      size_t j = 0;
      for (const SplashParticle& p : now) {
        while (j < before.size() && before[j].id < p.id) ++j;
        if (p.speed() < settings.min_speed) continue;  // drip or film, not thrown
        if (p.y - ground_under(asset.ground_profile(), p.x) < clearance) continue;  // run-up
        const float prev = j < before.size() && before[j].id == p.id
                               ? before[j].density_ratio
                               : std::numeric_limits<float>::infinity();
        // Kept only if some line's threshold lies in (n/n0 now, n/n0 before]: a possible birth.
        if (!(p.density_ratio < settings.threshold_max && prev >= settings.threshold_min &&
              p.density_ratio < prev))
          continue;
        s.sources_.push_back({p.id, p.x, p.y, p.vx, p.vy, p.density_ratio, prev,
                              spray_sprites_for_speed(settings, std::hypot(p.vx, p.vy)),
                              sprite_max_age(settings, p.y, p.vy, s.floor_y_)});
      }
    }
    s.first_[F] = uint32_t(s.sources_.size());
    // Frames without sources up to each frame (round the loop), at most 255.
    s.empty_run_.assign(F, 0);
    for (size_t pass = 0; pass < 2; ++pass)
      for (size_t f = 0; f < F; ++f) {
        const uint32_t before = s.empty_run_[(f + F - 1) % F];
        s.empty_run_[f] =
            s.first_[f + 1] > s.first_[f] ? 0 : uint8_t(std::min<uint32_t>(before + 1, 255));
      }
    // The window a build walks: back to the oldest birth that may still have a sprite in the air.
    float oldest = 0;
    for (const Source& src : s.sources_) oldest = std::max(oldest, src.max_age);
    const double ticks_per_second = placement.time_scale / placement.tick_seconds;
    s.history_ticks_ =
        std::min(s.history_ticks_, uint32_t(std::ceil(double(oldest) * ticks_per_second)) + 1);
    if (s.sources_.empty()) return s;  // no births: no flights, no records
    if (F >= (size_t(1) << 28))
      return Status(StatusCode::invalid_argument,
                    "spray: the asset has too many stored frames (at most 2^28)");
    const double asset_per_tick = placement.tick_seconds / placement.time_scale;
    s.flights_.reserve(s.history_ticks_);
    for (uint32_t i = 0; i < s.history_ticks_; ++i)
      s.flights_.push_back(flight(float(double(i) * asset_per_tick), settings.drag));
    s.passings_.resize(size_t(lines) * s.history_ticks_);
    s.head_tick_.assign(lines, kNoRecord);
    s.head_frame_.resize(lines);
    s.head_slot_.resize(lines);
    return s;
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, "out of memory creating spray sources");
  }
}

SprayBudget SprayBudget::of(uint32_t max_sprites, uint32_t lines_built) {
  if (lines_built == 0) return {1, 0};
  const uint64_t fair = max_sprites / lines_built;
  const uint64_t roomy = uint64_t(kSprayOverbook) * max_sprites / lines_built;
  if (roomy >= kSpraySlot)
    return {1, uint32_t(std::max<uint64_t>(fair, std::min<uint64_t>(roomy, kSprayRoomySlot)))};
  return {double(kSprayOverbook) * max_sprites / (double(lines_built) * kSpraySlot), kSpraySlot};
}

size_t spray_scratch_sprites(uint32_t max_sprites, uint32_t lines) {
  const uint64_t roomy =
      std::min<uint64_t>(uint64_t(kSprayOverbook) * max_sprites, uint64_t(kSprayRoomySlot) * lines);
  return size_t(std::max({uint64_t(max_sprites), roomy, uint64_t(kSpraySlot) * lines}));
}

uint32_t spray_keep(uint64_t before, uint32_t count, uint64_t total, uint32_t max_sprites) {
  if (total <= max_sprites) return count;
  const auto kept = [&](uint64_t n) { return n * max_sprites / total; };  // n, total < 2^32
  return uint32_t(kept(before + count) - kept(before));
}

bool SprayBudget::emits(uint32_t line) const {
  if (share >= 1) return true;
  const double u = double(line) * 0.6180339887498949;  // golden ratio: evenly spread for any share
  return u - std::floor(u) < share;
}

static_assert(kMaxBirthFramesPerTick < 16, "a passing keeps the frame count in 4 bits");

void SpraySystem::record(const LineSampler& sampler, uint32_t line, uint64_t tick) {
  const uint32_t H = history_ticks_, F = sampler.settings().frames;
  const uint64_t start = tick > H ? tick - H : 0;
  uint32_t* ring = passings_.data() + size_t(line) * H;
  // A record that ends after `tick` (or none: kNoRecord) or before the window's start is of
  // no use: walk afresh.
  uint64_t at = head_tick_[line];
  const bool fresh = at > tick || at < start;
  if (fresh) at = start;
  uint32_t from = head_frame_[line], slot = fresh ? uint32_t(at % H) : head_slot_[line];
  const auto note = [&](uint32_t to) {  // the tick after `from`'s passes the frames up to `to`
    const uint32_t gap = to >= from ? to - from : to + F - from;  // 0: no frame passed
    const uint32_t passed = std::min(gap, kMaxBirthFramesPerTick);
    if (++slot == H) slot = 0;
    ring[slot] = passed > empty_run_[to] ? to << 4 | passed : 0;  // not only frames without sources
    from = to;
  };
  if (!fresh && tick == at + 1 && tick == sampler.tick()) {
    note(sampler.frame(line));  // a line built every tick: the sampler has its frame already
  } else {
    LineSampler::Cursor cur = sampler.cursor(line, at);
    from = cur.frame();
    while (cur.tick() < tick) {
      cur.next();
      note(cur.frame());
    }
  }
  head_tick_[line] = tick;
  head_frame_[line] = from;
  head_slot_[line] = slot;
}

template <class Visit>
void SpraySystem::for_each_sprite(const LineSampler& sampler, uint32_t line, uint64_t tick,
                                  float across, Visit&& visit) {
  if (!settings_.enabled || tick == 0 || sources_.empty()) return;
  const SpraySettings& st = settings_;
  const float threshold = thresholds_[line];
  const uint32_t F = sampler.settings().frames, H = history_ticks_;
  const float spacing = placement_.line_spacing * across;
  const uint64_t start = tick > H ? tick - H : 0;
  record(sampler, line, tick);
  // The births of one tick: sources in the `passed` stored frames up to `to`.
  const auto births = [&](uint64_t born, uint32_t to, uint32_t passed) {
    const Flight& fl = flights_[tick - born];  // the same for every sprite born then
    const float age = fl.age;
    for (uint32_t back = passed; back-- > 0;) {
      const uint32_t f = to >= back ? to - back : to + F - back;
      for (const Source& src : sources(f)) {
        if (age > src.max_age) continue;  // every sprite of it is back in the water
        if (!(src.density_ratio < threshold) || src.previous_density_ratio < threshold) continue;
        // hash64(seed, line, f << 32 | id, born), the line's half hashed once at create
        const uint64_t event =
            detail::hash64_rest(line_hash_[line], uint64_t(f) << 32 | src.id, born);
        for (uint32_t m = 0; m < src.sprites; ++m) {
          const uint64_t h1 = detail::mix64(event + (m + 1) * 0x9e3779b97f4a7c15ull);
          const Uniform3 life = uniform3(h1);
          const float lifespan = st.lifespan_min + life.a * (st.lifespan_max - st.lifespan_min);
          if (!(age < lifespan)) continue;
          const uint64_t h2 = detail::mix64(h1), h3 = detail::mix64(h2);
          const Uniform3 kick = uniform3(h2), at = uniform3(h3);
          const float vx = src.vx + st.spread_speed * (2 * kick.a - 1);
          const float vy = src.vy + st.spread_speed * (2 * kick.b - 1);
          const float vz = st.spread_speed * (2 * kick.c - 1);
          const float y0 = src.y + st.spread * (at.b - 0.5f);
          const float y = y0 + vy * fl.reach - fl.y_fall;
          if (y < std::min(y0, floor_y_)) continue;  // back in the water
          Sprite sp;
          sp.x = src.x + st.spread * (at.a - 0.5f) + vx * fl.reach;
          sp.y = y;
          // The line stands for the crest over its spacing: start anywhere across it.
          sp.dz = spacing * (at.c - 0.5f) + vz * fl.reach;
          sp.vx = vx * fl.decay;
          sp.vy = vy * fl.decay - fl.vy_drop;
          sp.vz = vz * fl.decay;
          sp.size = 0.5f + life.b;                                   // 0.5 .. 1.5 x size
          sp.alpha = (0.5f + 0.5f * life.c) * (1 - age / lifespan);  // fades as it dies
          if (!visit(sp)) return false;
        }
      }
    }
    return true;
  };
  // Each tick's births, oldest first: sources in the stored frames it passed (the last few when
  // a line races). The ticks with births are picked out of the record without a branch on it
  // (which ticks have them is as good as random), then their births replayed in order.
  const uint32_t* ring = passings_.data() + size_t(line) * H;
  const uint32_t back = uint32_t(tick - start), last = head_slot_[line];  // back <= H
  uint32_t slot = last >= back ? last - back : last + H - back;           // start's slot
  struct Passing {
    uint64_t born;
    uint32_t p;
  };
  constexpr uint32_t kBatch = 32;
  Passing found[kBatch];
  uint32_t n = 0;
  for (uint64_t born = start + 1; born <= tick; ++born) {
    if (++slot == H) slot = 0;
    found[n] = {born, ring[slot]};
    n += found[n].p != 0;
    if (n == kBatch) {
      for (uint32_t i = 0; i < n; ++i)
        if (!births(found[i].born, found[i].p >> 4, found[i].p & 15)) return;
      n = 0;
    }
  }
  for (uint32_t i = 0; i < n; ++i)
    if (!births(found[i].born, found[i].p >> 4, found[i].p & 15)) return;
}

uint32_t SpraySystem::count_line(const LineSampler& sampler, uint32_t line, uint64_t tick) {
  uint32_t n = 0;
  for_each_sprite(sampler, line, tick, 1.0f, [&n](const Sprite&) {
    ++n;
    return true;
  });
  return n;
}

uint32_t SpraySystem::emit_line(const LineSampler& sampler, uint32_t line, uint64_t tick, float z,
                                float scale, float across, SpraySprite* out, uint32_t capacity) {
  const float size = settings_.size * scale;
  const float vscale = float(scale / placement_.time_scale);  // Froude: v x sqrt(lambda)
  const auto& c = settings_.spray_colour;
  uint32_t n = 0;
  if (capacity == 0) return 0;
  for_each_sprite(sampler, line, tick, across, [&](const Sprite& s) {
    out[n++] = {s.x * scale, s.y * scale,    z + s.dz * scale, size * s.size, c[0],         c[1],
                c[2],        c[3] * s.alpha, s.vx * vscale,    s.vy * vscale, s.vz * vscale};
    return n < capacity;
  });
  return n;
}

}  // namespace breakwave
