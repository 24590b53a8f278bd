// fdphong/reference/arithmetic.hpp: the number formats the CPU reference model computes in.
//
// The paper's rasterization anomaly (its Fig. 3 and Fig. 5) is a numerical effect: forward
// differences accumulate rounding, so a vertex reached along two accumulation paths gets two
// different coordinates. To reproduce it the reference model runs its subdivision datapath
// (difference vectors, accumulations) and its edge-function setup in a selectable format:
//
//   Arithmetic::Float32    IEEE 754 binary32, round to nearest even (computed in double, then
//                          rounded once: double has 53 >= 2*24+2 bits, so this double rounding
//                          is innocuous for + - * / and gives the correctly rounded binary32).
//   Arithmetic::Float16    IEEE 754 binary16, emulated the same way (53 >= 2*11+2): normals,
//                          subnormals (quantum 2^-24), overflow to +-infinity above 65520.
//   Arithmetic::Fixed16_16 two's-complement Q16.16 in 32 bits: range [-32768, 32768 - 2^-16],
//                          quantum 2^-16; products and quotients rounded to nearest even on
//                          the quantum, computed exactly in 64-bit integers; results saturate.
//   Arithmetic::Fixed24_8  two's-complement Q24.8 in 32 bits: range [-2^23, 2^23 - 2^-8],
//                          quantum 2^-8 (the classic 8-bit subpixel grid); same rounding.
//
// Every value of every format is exactly representable as a double, so the model carries format
// values in doubles and FormatArithmetic rounds the result of each operation to the format.
// No GL; header-only declarations, definitions in src/reference/arithmetic.cpp.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace fdphong::reference {

/// A number format of the subdivision and setup datapath. See the file comment.
enum class Arithmetic { Float32, Float16, Fixed16_16, Fixed24_8 };

/// All formats, in the order reports list them.
inline constexpr std::array<Arithmetic, 4> kAllArithmetics = {Arithmetic::Float32, Arithmetic::Float16,
                                                              Arithmetic::Fixed16_16, Arithmetic::Fixed24_8};

/// Stable lower-case name: "float32", "float16", "fixed16.16", "fixed24.8".
const char* arithmeticName(Arithmetic format);

/// Inverse of arithmeticName(); nullopt for an unknown name.
std::optional<Arithmetic> parseArithmetic(std::string_view name);

/// The largest finite magnitude of the format (65504 for binary16, 32768 - 2^-16 for Q16.16...).
double formatMaxMagnitude(Arithmetic format);

/// The spacing of representable values at magnitude |value| (an ulp for the float formats, the
/// constant quantum for fixed point). Used by tests and by the stress generator to place
/// adversarial coordinates.
double formatQuantumAt(Arithmetic format, double value);

/// Rounds a double to the nearest binary16 value (ties to even), with subnormals; values whose
/// magnitude is at least 65520 become +-infinity. NaN stays NaN.
double roundToFloat16(double value);

/// Rounds to the nearest value of `format` (ties to even). Fixed point saturates at its range.
double roundToFormat(Arithmetic format, double value);

/// The four basic operations of one format: each result is the exact result rounded once to the
/// format (see the file comment). Operands are expected to be values of the format already.
struct FormatArithmetic {
  Arithmetic format = Arithmetic::Float32;

  double round(double value) const { return roundToFormat(format, value); }
  double add(double a, double b) const;
  double sub(double a, double b) const;
  double mul(double a, double b) const;
  /// Division; division by zero gives +-infinity for floats and saturates for fixed point.
  double div(double a, double b) const;
};

}  // namespace fdphong::reference
