// Spray emitters per line, keyed by the stable splash-particle ids (paper sec. 4).
#include "spray.hpp"

#include <algorithm>
#include <cmath>

#include "random.hpp"

namespace breakwave {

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
      s.lifespan_max < s.lifespan_min || s.lifespan_max > 3600)
    return bad("spray.lifespan_min/max must satisfy 0 < min <= max <= 3600 s");
  if (!finite(s.size) || s.size < 0 || !finite(s.spread) || s.spread < 0)
    return bad("spray.size and spray.spread must be finite and >= 0");
  for (float c : s.spray_colour)
    if (!finite(c)) return bad("spray.spray_colour must be finite");
  for (float c : s.water_colour)
    if (!finite(c)) return bad("spray.water_colour must be finite");
  if (s.max_sprites > (1u << 24)) return bad("spray.max_sprites must be at most 16777216");
  return {};
}

uint32_t spray_sprites_for_speed(const SpraySettings& s, float speed) {
  const double extra = std::floor(std::max(0.0f, speed) * double(s.sprites_per_speed));
  return uint32_t(std::min<double>(s.max_sprites_per_particle, 1.0 + std::min(extra, 1e6)));
}

Result<SpraySystem> SpraySystem::create(const SpraySettings& settings, uint32_t lines,
                                        size_t max_splash, uint64_t seed, double tick_seconds,
                                        double time_scale) {
  if (Status st = validate_spray_settings(settings); !st.ok()) return st;
  try {
    SpraySystem s;
    s.settings_ = settings;
    s.seed_ = seed;
    s.tick_seconds_ = tick_seconds;
    s.time_scale_ = time_scale;
    s.capacity_ = max_splash;
    s.thresholds_.resize(lines);
    for (uint32_t k = 0; k < lines; ++k) {
      const double u = detail::unit_double(detail::hash64(seed, k, 0x7468726573ull));  // "thres"
      s.thresholds_[k] =
          float(settings.threshold_min + u * (settings.threshold_max - settings.threshold_min));
    }
    s.emitters_.resize(2 * size_t(lines) * max_splash);
    s.side_.assign(lines, 0);
    s.counts_.assign(lines, 0);
    return s;
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, "out of memory creating spray state");
  }
}

uint32_t SpraySystem::update_line(uint32_t line, FrameView frame, uint64_t tick, bool restart) {
  if (!settings_.enabled) return 0;
  const Emitter* old = current(line);
  Emitter* next = emitters_.data() + (2 * size_t(line) + (side_[line] ^ 1)) * capacity_;
  const uint32_t old_count = restart ? 0 : counts_[line];
  const float threshold = thresholds_[line];
  uint32_t n = 0, o = 0, sprites = 0;
  // Merge by id: sources still below the threshold keep their emitter, new ones get one,
  // the rest (back in the water body or gone) lose it.
  for (uint32_t index = 0; index < frame.splash.size(); ++index) {
    const SplashParticle& p = frame.splash[index];
    if (!(p.density_ratio < threshold) || n == capacity_) continue;
    while (o < old_count && old[o].id < p.id) ++o;
    Emitter e;
    if (o < old_count && old[o].id == p.id) {
      e = old[o++];
    } else {
      const uint64_t bits = detail::hash64(seed_, line, p.id, tick);
      const double life_s =
          settings_.lifespan_min +
          detail::unit_double(bits) * double(settings_.lifespan_max - settings_.lifespan_min);
      e = {
          p.id, spray_sprites_for_speed(settings_, p.speed()),
          tick, std::max<uint64_t>(1, uint64_t(std::llround(life_s * time_scale_ / tick_seconds_))),
          bits, index};
    }
    e.particle = index;
    sprites += tick - e.birth_tick < e.life_ticks ? e.sprites : 1;
    next[n++] = e;
  }
  side_[line] ^= 1;
  counts_[line] = n;
  return sprites;
}

void SpraySystem::emit_line(uint32_t line, FrameView frame, uint64_t tick, float z, float scale,
                            SpraySprite* out) const {
  if (!settings_.enabled) return;
  const Emitter* e = current(line);
  const uint32_t count = counts_[line];
  const float size = settings_.size * scale, spread = settings_.spread * scale;
  // update_line saw this frame and noted where each emitter's source is in it.
  for (uint32_t o = 0; o < count; ++o) {
    const Emitter& em = e[o];
    if (em.particle >= frame.splash.size() || frame.splash[em.particle].id != em.id)
      continue;  // another frame
    const SplashParticle& p = frame.splash[em.particle];
    const uint64_t age = tick - em.birth_tick;
    const float x = p.x * scale, y = p.y * scale;
    if (age >= em.life_ticks) {  // spent: the particle is water again
      const auto& c = settings_.water_colour;
      *out++ = {x, y, z, size, c[0], c[1], c[2], c[3]};
      continue;
    }
    const float life = float(age) / float(em.life_ticks);
    const auto& c = settings_.spray_colour;
    for (uint32_t m = 0; m < em.sprites; ++m) {
      // Scatter around the source, widening with age; z spread breaks the line pattern.
      // Three independent 21-bit fields of one hash, straight to float (no double).
      const uint64_t h = detail::mix64(em.seed + m * 0x9e3779b97f4a7c15ull);
      constexpr float kUnit = 0x1.0p-21f;
      const float ox = float(uint32_t(h >> 43)) * kUnit - 0.5f;
      const float oy = float(uint32_t(h >> 22) & 0x1fffffu) * kUnit - 0.5f;
      const float oz = float(uint32_t(h >> 1) & 0x1fffffu) * kUnit - 0.5f;
      const float r = spread * (0.5f + life);
      *out++ = {x + ox * r, y + oy * r, z + oz * r, size * (1.0f - 0.5f * life),
                c[0],       c[1],       c[2],       c[3] * (1.0f - life)};
    }
  }
}

}  // namespace breakwave
