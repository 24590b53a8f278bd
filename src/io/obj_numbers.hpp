// src/io/obj_numbers.hpp: the OBJ loader's own reading of every number (private to src/io).
//
// tinyobjloader turns a number it cannot read into 0 (`v nan 0 0`, `v 1.0x 2 3`) or into inf
// (`v 1e999 0 0`), and fills missing components with defaults, without a word. This pass runs
// before it over the same text, split into lines and tokens exactly as tinyobjloader splits them,
// and refuses every such line with an error naming the file, the line and the token. It also
// keeps the positions in double, so the loader can re-centre each object before rounding to float.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fdphong::io::detail {

struct ObjNumbers {
  /// x, y, z of every `v` line in file order: the i-th `v` line is tinyobjloader's vertex i.
  std::vector<double> positions;
  std::size_t normalLines = 0;  ///< `vn` lines read (checked, values left to tinyobjloader)
  std::size_t texCoordLines = 0;  ///< `vt` lines read
};

/// Checks every `v`, `vn`, `vt` and `f` line of `text`: numbers are decimal (what tinyobjloader's
/// own parser reads: sign, digits, point, exponent), consumed completely, finite and within the
/// float range; a `v` line has 3, 4 (w) or 6 (r g b) numbers, `vn` 3, `vt` 2 or 3; face corners are
/// v, v/vt, v//vn or v/vt/vn with non-zero integer indices. Returns "<file>:<line>: <problem>" for
/// the first bad line, or an empty string with `out` filled.
std::string readObjNumbers(const std::string& text, const std::string& file, ObjNumbers& out);

}  // namespace fdphong::io::detail
