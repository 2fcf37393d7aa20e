#pragma once

namespace breakwave::bake {

// "breakwave-bake X.Y.Z": stored in AssetMetadata::tool_version.
const char* tool_version();

}  // namespace breakwave::bake
