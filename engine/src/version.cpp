// The engine library's version string.
#include "breakwave/engine/version.hpp"

namespace breakwave::engine {

const char* version() { return "breakwave-engine " BREAKWAVE_VERSION; }

}  // namespace breakwave::engine
