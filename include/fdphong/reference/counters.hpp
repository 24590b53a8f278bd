// fdphong/reference/counters.hpp: operation counters that the running reference code increments.
//
// Table 1 of the paper is reproduced from these counters, never from constants: every counter
// below is incremented at the line of code that performs the operation (a stack push in
// RecursiveSubdivision, a vertex emitted by ForwardDifferenceSubdivision, a projection in the
// pipeline...). docs/paper-model.md explains which counter feeds which Table 1 number.
#pragma once

#include <cstdint>

namespace fdphong::reference {

/// Counts of the operations the paper's complexity analysis (its §IV, Table 1) compares.
/// Plain aggregate: value-initialise, pass a pointer to the code being measured, read after.
struct OperationCounters {
  // -- Memory (Table 1 row 1). One access = one vertex record read or written. ----------------
  std::uint64_t memoryReads = 0;  ///< vertex records read (stack pops: 3 each; FD: the parent read)
  std::uint64_t memoryWrites = 0;  ///< vertex records written (stack pushes: 3 each; FD: 1 per vertex)
  std::uint64_t stackPushes = 0;  ///< triangle pushes of the recursive scheme (3 writes each)
  std::uint64_t stackPops = 0;  ///< triangle pops of the recursive scheme (3 reads each)
  std::uint64_t maxStackDepth = 0;  ///< deepest stack, in triangles (the recursive scheme's memory size)

  // -- Vertex generation (not in Table 1; reported for context). -------------------------------
  std::uint64_t verticesGenerated = 0;  ///< vertices computed by subdivision, duplicates included
  std::uint64_t vectorAdditions = 0;  ///< forward-difference accumulation steps (whole vertex records)
  std::uint64_t attributeInterpolations = 0;  ///< scalar attributes carried through subdivision

  // -- Projection (Table 1 row 2). ---------------------------------------------------------------
  std::uint64_t projectiveTransforms = 0;  ///< 4x4 matrix times eye-space position
  std::uint64_t perspectiveDivisions = 0;  ///< divisions by clip w (always paired with the above)

  // -- Triangle tests (Table 1 row 3). -------------------------------------------------------------
  std::uint64_t clipCullTests = 0;  ///< back-face cull + frustum clip test of one triangle
  std::uint64_t hTests = 0;  ///< specular H tests of triangle filtering (not in Table 1)

  // -- Attribute setup (Table 1 row 4). ------------------------------------------------------------
  std::uint64_t matrixInversions3x3 = 0;  ///< screen-vertex matrix inversions (per set-up triangle)
  std::uint64_t matrixMultiplications3x3 = 0;  ///< plane-equation setup of one attribute: M^-1 * f
  std::uint64_t matrixMultiplications1x3 = 0;  ///< re-setup of a shared plane for one sub-triangle

  /// Table 1 row 1: reads plus writes.
  std::uint64_t memoryAccesses() const { return memoryReads + memoryWrites; }

  /// Table 1 row 4: setup cost in 3x3-multiplication equivalents, a 1x3 multiplication counted as
  /// a third of a 3x3 one (the paper's "80*(1/3) + 5"). Not rounded.
  double setupCost3x3Equivalent() const {
    return double(matrixMultiplications3x3) + double(matrixMultiplications1x3) / 3.0;
  }
};

}  // namespace fdphong::reference
