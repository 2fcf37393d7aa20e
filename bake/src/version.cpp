// The bake library's version string, recorded in every asset it writes.
#include "breakwave/bake/version.hpp"

namespace breakwave::bake {

const char* tool_version() { return "breakwave-bake " BREAKWAVE_VERSION; }

}  // namespace breakwave::bake
