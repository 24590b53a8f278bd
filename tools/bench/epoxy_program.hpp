// The bench's own peers (CPU recursive, lean) compile their GLSL through libepoxy, independent of
// the library's program assembly: one vertex and one fragment stage, linked into a program.
#pragma once

#include <fdphong/result.hpp>

#include <cstdint>
#include <string>

namespace fdphong::bench {

/// Compiles and links the two stages; on failure the error starts with `what` and carries the
/// driver's log (and, for a stage, its source), and nothing is left behind.
Result<std::uint32_t> buildEpoxyProgram(const std::string& what, const std::string& vertex,
                                        const std::string& fragment);

}  // namespace fdphong::bench
