// Loop search over sampled outline profiles, then the seam and motion statistics.
#include "breakwave/bake/pipeline/loop_finder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "breakwave/bake/pipeline/outline_profile.hpp"

namespace breakwave::bake {

namespace {

Status bad(std::string what) {
  return {StatusCode::invalid_argument, "loop finder: " + std::move(what)};
}

double wrap_phase(double d) { return std::remainder(d, 2 * std::numbers::pi); }

// Every frame's top and low profile, frame after frame, `samples` floats each.
struct Profiles {
  size_t samples = 0;
  std::vector<float> top, low;
  const float* top_of(size_t f) const { return top.data() + f * samples; }
  const float* low_of(size_t f) const { return low.data() + f * samples; }
};

ProfileDistance distance(const Profiles& p, size_t a, size_t b, double w) {
  const size_t n = p.samples;
  return profile_distance({p.top_of(a), n}, {p.low_of(a), n}, {p.top_of(b), n}, {p.low_of(b), n},
                          w);
}

// D^2 only, giving up once it exceeds `bound` (most pairs are far from the best one).
double mean_square_bounded(const Profiles& p, size_t a, size_t b, double w, double bound) {
  const float *ta = p.top_of(a), *tb = p.top_of(b), *la = p.low_of(a), *lb = p.low_of(b);
  const double limit = bound * static_cast<double>(p.samples) * (1 + w);
  double sum = 0;
  for (size_t i = 0; i < p.samples; ++i) {
    const double dt = ta[i] - tb[i], dl = la[i] - lb[i];
    sum += dt * dt + w * dl * dl;
    if (sum > limit) return INFINITY;
  }
  return sum / (static_cast<double>(p.samples) * (1 + w));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

Status validate(std::span<const RecordedFrame> frames, double frame_interval,
                const LoopSettings& s) {
  if (!(frame_interval > 0) || !std::isfinite(frame_interval))
    return bad("frame_interval must be positive");
  if (!(s.period >= 0) || !std::isfinite(s.period)) return bad("period must be >= 0 seconds");
  if (s.period > 0 && !(s.min_periods > 0)) return bad("min_periods must be positive");
  if (s.period > 0 && s.max_periods != 0 && !(s.max_periods >= s.min_periods))
    return bad("max_periods must be 0 or at least min_periods");
  if (s.period == 0 && s.min_frames < 1) return bad("min_frames must be at least 1");
  if (!(s.phase_tolerance >= 0)) return bad("phase_tolerance must be >= 0");
  if (s.samples < 2) return bad("samples must be at least 2");
  if (!(s.overturn_weight >= 0) || !std::isfinite(s.overturn_weight))
    return bad("overturn_weight must be >= 0");
  for (size_t f = 0; f < frames.size(); ++f)
    if (frames[f].outline.empty())
      return bad("frame " + std::to_string(f) + " has an empty outline");
  return {};
}

Profiles sample_all(std::span<const RecordedFrame> frames, int samples) {
  Profiles p;
  p.samples = static_cast<size_t>(samples);
  p.top.resize(frames.size() * p.samples);
  p.low.resize(frames.size() * p.samples);
  const ProfileSampling sampling = loop_sampling(frames, samples);
  for (size_t f = 0; f < frames.size(); ++f)
    sample_profile(frames[f].outline, sampling, {p.top.data() + f * p.samples, p.samples},
                   {p.low.data() + f * p.samples, p.samples});
  return p;
}

}  // namespace

ProfileSampling loop_sampling(std::span<const RecordedFrame> frames, int samples) {
  float x_lo = INFINITY, x_hi = -INFINITY;
  for (const RecordedFrame& f : frames)
    for (const Vec2f& p : f.outline) {
      x_lo = std::min(x_lo, p.x);
      x_hi = std::max(x_hi, p.x);
    }
  return {x_lo, std::max(x_hi - x_lo, 1e-6f) / static_cast<float>(samples - 1)};
}

Result<LoopResult> find_loop(std::span<const RecordedFrame> frames, double frame_interval,
                             const LoopSettings& settings) {
  if (Status s = validate(frames, frame_interval, settings); !s.ok()) return s;
  const size_t n = frames.size();
  const bool phased = settings.period > 0;

  // Loop lengths in frames. With a wavemaker the phase tolerance lets the length fall
  // short of min_periods (or exceed max_periods) by the same fraction of a period.
  size_t min_len = settings.min_frames, max_len = settings.max_frames ? settings.max_frames : n;
  if (phased) {
    const double frames_per_period = settings.period / frame_interval;
    const double slack = settings.phase_tolerance / (2 * std::numbers::pi);
    min_len = static_cast<size_t>(
        std::max(1.0, std::ceil((settings.min_periods - slack) * frames_per_period)));
    max_len =
        settings.max_periods > 0
            ? static_cast<size_t>(std::floor((settings.max_periods + slack) * frames_per_period))
            : n;
  }
  if (n == 0 || settings.first_frame + min_len >= n)
    return bad("the recording has " + std::to_string(n) +
               " frames, too few for a loop of at least " + std::to_string(min_len) +
               " frames starting at frame " + std::to_string(settings.first_frame));

  const Profiles profiles = sample_all(frames, settings.samples);
  const double w = settings.overturn_weight;
  LoopResult best;
  double best_ms = INFINITY;
  for (size_t a = settings.first_frame; a + min_len < n; ++a) {
    const size_t b_last = std::min(n - 1, a + max_len);
    for (size_t b = a + min_len; b <= b_last; ++b) {
      const double dphase = wrap_phase(frames[b].wavemaker_phase - frames[a].wavemaker_phase);
      if (phased && std::abs(dphase) > settings.phase_tolerance) continue;
      ++best.candidates;
      const double ms = mean_square_bounded(profiles, a, b, w, best_ms);
      if (ms < best_ms) {  // strict: ties keep the earliest, shortest segment
        best_ms = ms;
        best.start = static_cast<uint32_t>(a);
        best.end = static_cast<uint32_t>(b);
        best.phase_error = dphase;
      }
    }
  }
  if (best.candidates == 0)
    return bad("no pair of frames " + std::to_string(min_len) + " to " + std::to_string(max_len) +
               " frames apart has wavemaker phases within phase_tolerance = " +
               std::to_string(settings.phase_tolerance) + " rad");

  const ProfileDistance seam = distance(profiles, best.start, best.end, w);
  best.seam_error_rms = std::sqrt(seam.mean_square);
  best.seam_error_max = seam.max_abs;
  std::vector<double> motion_rms, motion_max;
  for (size_t f = best.start; f < best.end; ++f) {
    const ProfileDistance d = distance(profiles, f, f + 1, w);
    motion_rms.push_back(std::sqrt(d.mean_square));
    motion_max.push_back(d.max_abs);
  }
  best.frame_motion_rms = median(std::move(motion_rms));
  best.frame_motion_max = median(std::move(motion_max));
  std::vector<double> range(profiles.samples);
  for (size_t i = 0; i < profiles.samples; ++i) {
    float lo = INFINITY, hi = -INFINITY;
    for (size_t f = best.start; f < best.end; ++f) {
      lo = std::min(lo, profiles.top_of(f)[i]);
      hi = std::max(hi, profiles.top_of(f)[i]);
    }
    range[i] = hi - lo;
  }
  best.wave_height = median(std::move(range));
  return best;
}

}  // namespace breakwave::bake
