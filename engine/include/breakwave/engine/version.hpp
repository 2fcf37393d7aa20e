#pragma once

namespace breakwave::engine {

const char* version();

}  // namespace breakwave::engine
