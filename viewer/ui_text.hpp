// Text helpers shared by the viewer's panel (ui.cpp) and overlays (overlays.cpp).
#pragma once

#include <cstdint>
#include <string>

namespace fdphong::viewer {

/// `n` with thousands separators: 1234567 -> "1,234,567".
inline std::string thousands(std::uint64_t n) {
  std::string s = std::to_string(n);
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
  return s;
}

}  // namespace fdphong::viewer
