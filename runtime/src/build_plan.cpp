// begin_build and end_build: the plan of one build. The lines the view needs (culling.cpp),
// then the offsets that let every stage write its own disjoint part of the output, the output
// sized, and the stages with their item counts; end_build fills in the frame's statistics.
#include <algorithm>

#include "wave_instance_impl.hpp"

namespace breakwave {

Result<BuildPlan> WaveInstance::begin_build(const View& view, FrameGeometry& out) {
  Impl& m = *impl_;
  m.choose_lines(view);

  // Offsets: vertices per built line, triangles per strip (known exactly); no links yet.
  m.vbase[0] = 0;
  for (uint32_t b = 0; b < m.built_count; ++b) {
    m.vbase[b + 1] = m.vbase[b] + uint32_t(m.line_outline(b).size());
    m.prev_link[b] = m.next_link[b] = nullptr;
  }
  m.tri_base[0] = 0;
  for (uint32_t s = 0; s < m.strip_count; ++s) {
    const size_t na = m.line_outline(m.strip_first[s]).size(),
                 nb = m.line_outline(m.strip_first[s] + 1).size();
    m.tri_base[s + 1] = m.tri_base[s] + strip_triangle_count(na, nb);
  }

  try {
    // First use: reserve the most any frame can need, so later frames never allocate.
    const FrameCounts most = output_bounds();
    if (out.sprites.capacity() < most.sprites) out.sprites.reserve(most.sprites);
    if (m.spans) {  // build_into: vertices and indices go straight into the caller's spans
      m.out_vertices = m.spans->vertices.data(), m.out_indices = m.spans->indices.data();
      m.out_velocities = m.spans->velocities.empty() ? nullptr : m.spans->velocities.data();
    } else {
      if (out.vertices.capacity() < most.vertices) out.vertices.reserve(most.vertices);
      if (out.indices.capacity() < most.indices) out.indices.reserve(most.indices);
      out.vertices.resize(m.vbase[m.built_count]);
      out.indices.resize(size_t(3) * m.tri_base[m.strip_count]);
      m.out_vertices = out.vertices.data(), m.out_indices = out.indices.data(),
      m.out_velocities = nullptr;
    }
  } catch (const std::bad_alloc&) {
    return Status(StatusCode::out_of_memory, "out of memory sizing the frame geometry");
  }
  m.surface_box = m.current_box();
  m.building = true;
  ++m.build_number;

  BuildPlan plan;
  const StageLayout& L = m.stages;
  plan.stage_count = L.count();
  plan.items[L.tiling()] = m.strip_count;
  for (uint32_t p = 0; p < L.passes; ++p) {
    plan.items[L.smoothing(p)] = m.built_count;
    plan.phase[L.smoothing(p)] = BuildPhase::smoothing;
  }
  plan.items[L.normals()] = m.built_count;
  plan.phase[L.normals()] = BuildPhase::normals;
  plan.items[L.spray_update()] = m.built_count;
  plan.items[L.spray_plan()] = 1;
  plan.items[L.spray_emit()] = m.built_count;
  for (uint32_t st : {L.spray_update(), L.spray_plan(), L.spray_emit()})
    plan.phase[st] = BuildPhase::spray;
  return plan;
}

Status WaveInstance::end_build(FrameGeometry& out) {
  Impl& m = *impl_;
  if (!m.building) return Status(StatusCode::invalid_argument, "end_build without begin_build");
  m.building = false;
  FrameStats& st = out.stats;
  st.lines_total = m.settings.lines;
  st.lines_built = m.built_count;
  st.vertices = m.vbase[m.built_count];
  st.triangles = m.tri_base[m.strip_count];
  st.sprites = uint32_t(out.sprites.size());
  if (m.placed) m.sprites_to_world(out);
  st.advance_ms = m.last_advance_ms;
  return {};
}

}  // namespace breakwave
