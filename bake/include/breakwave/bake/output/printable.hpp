// Text from a file (an asset's strings, a scene's name) made safe for a terminal.
#pragma once

#include <string>
#include <string_view>

namespace breakwave::bake {

// `text` with every byte outside printable ASCII (controls such as ESC, DEL, and non-ASCII)
// written as \xHH, and '\' as "\\", so no escape sequence reaches the terminal and the
// original bytes can be read back from what is shown.
std::string printable(std::string_view text);

}  // namespace breakwave::bake
