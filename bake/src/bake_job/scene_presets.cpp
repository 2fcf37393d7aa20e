// Resolution presets and the scene text stored in the asset (bake_job.hpp).
#include <sstream>

#include "breakwave/bake/bake_job.hpp"

namespace breakwave::bake {

Result<Preset> parse_preset(const std::string& name) {
  if (name == "draft") return Preset::draft;
  if (name == "default") return Preset::standard;
  if (name == "fine") return Preset::fine;
  return Status(StatusCode::invalid_argument,
                "--preset " + name + " is not one of: draft, default, fine");
}

const char* preset_name(Preset preset) {
  switch (preset) {
    case Preset::draft:
      return "draft";
    case Preset::fine:
      return "fine";
    case Preset::standard:
      break;
  }
  return "default";
}

Result<Scene> load_baked_scene(const std::string& path, Preset preset,
                               const std::vector<std::string>& overrides,
                               std::string* bake_settings) {
  auto scene = load_scene(path, overrides);
  if (!scene.ok()) return scene;
  std::vector<std::string> all = overrides;
  if (preset != Preset::standard) {
    // l0 x 2 halves the particles per direction: a factor 4 in 2D.
    const double factor = preset == Preset::draft ? 2.0 : 0.5;
    std::ostringstream l0;
    l0.precision(17);
    l0 << "physics.l0=" << scene.value().solver.l0 * factor;
    all.push_back(l0.str());
    scene = load_scene(path, all);
    if (!scene.ok())
      return Status(scene.status().code(),
                    scene.status().message() + " (preset " + preset_name(preset) + ")");
  }
  if (bake_settings != nullptr) {
    // The file's text, then what changed it, as TOML comments (no paths or dates: two
    // bakes of the same scene and settings must give the same bytes).
    Result<std::string> text = read_scene_text(path);
    if (!text.ok()) return text.status();
    std::string s = std::move(text.value());
    if (!s.empty() && s.back() != '\n') s += '\n';
    s += "# breakwave-bake bake --preset ";
    s += preset_name(preset);
    s += '\n';
    for (const std::string& o : all) s += "# --set " + o + '\n';
    *bake_settings = std::move(s);
  }
  return scene;
}

}  // namespace breakwave::bake
