// Number formats of the reference model. See fdphong/reference/arithmetic.hpp.
#include <fdphong/reference/arithmetic.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

namespace fdphong::reference {
namespace {

int fixedFractionBits(Arithmetic format) { return format == Arithmetic::Fixed16_16 ? 16 : 8; }

bool isFixed(Arithmetic format) { return format == Arithmetic::Fixed16_16 || format == Arithmetic::Fixed24_8; }

constexpr std::int64_t kRawMin = -(std::int64_t(1) << 31);
constexpr std::int64_t kRawMax = (std::int64_t(1) << 31) - 1;

std::int64_t saturateRaw(std::int64_t raw) { return raw < kRawMin ? kRawMin : (raw > kRawMax ? kRawMax : raw); }

/// The raw 32-bit integer of a fixed-point value (the value times 2^fractionBits), saturated.
std::int64_t toRaw(Arithmetic format, double value) {
  if (std::isnan(value)) return 0;
  double scaled = std::ldexp(value, fixedFractionBits(format));  // exact: power-of-two scaling
  if (scaled <= double(kRawMin)) return kRawMin;
  if (scaled >= double(kRawMax)) return kRawMax;
  return std::int64_t(std::nearbyint(scaled));  // default rounding mode: nearest, ties to even
}

double fromRaw(Arithmetic format, std::int64_t raw) { return std::ldexp(double(raw), -fixedFractionBits(format)); }

/// numerator / 2^shift rounded to nearest, ties to even, for shift >= 1.
std::int64_t shiftRoundNearestEven(std::int64_t numerator, int shift) {
  const std::int64_t divisor = std::int64_t(1) << shift;
  std::int64_t floorPart = numerator / divisor;  // truncates toward zero: make it floor division
  if (numerator % divisor < 0) --floorPart;
  std::int64_t remainder = numerator - floorPart * divisor;  // in [0, divisor)
  std::int64_t half = divisor / 2;
  if (remainder > half || (remainder == half && (floorPart & 1) != 0)) ++floorPart;
  return floorPart;
}

/// numerator / denominator rounded to nearest, ties to even (denominator != 0).
std::int64_t divideRoundNearestEven(std::int64_t numerator, std::int64_t denominator) {
  if (denominator < 0) {
    numerator = -numerator;
    denominator = -denominator;
  }
  std::int64_t quotient = numerator / denominator;  // truncates toward zero
  std::int64_t remainder = numerator % denominator;
  if (remainder < 0) {  // make it floor division
    --quotient;
    remainder += denominator;
  }
  std::int64_t twice = remainder * 2;
  if (twice > denominator || (twice == denominator && (quotient & 1) != 0)) ++quotient;
  return quotient;
}

}  // namespace

const char* arithmeticName(Arithmetic format) {
  switch (format) {
    case Arithmetic::Float32: return "float32";
    case Arithmetic::Float16: return "float16";
    case Arithmetic::Fixed16_16: return "fixed16.16";
    case Arithmetic::Fixed24_8: return "fixed24.8";
  }
  return "?";
}

std::optional<Arithmetic> parseArithmetic(std::string_view name) {
  for (Arithmetic format : kAllArithmetics) {
    if (name == arithmeticName(format)) return format;
  }
  return std::nullopt;
}

double formatMaxMagnitude(Arithmetic format) {
  switch (format) {
    case Arithmetic::Float32: return double(std::numeric_limits<float>::max());
    case Arithmetic::Float16: return 65504.0;
    case Arithmetic::Fixed16_16:
    case Arithmetic::Fixed24_8: return fromRaw(format, kRawMax);
  }
  return 0.0;
}

double formatQuantumAt(Arithmetic format, double value) {
  if (isFixed(format)) return std::ldexp(1.0, -fixedFractionBits(format));
  const int mantissaBits = format == Arithmetic::Float32 ? 24 : 11;
  const int minExponent = format == Arithmetic::Float32 ? -126 : -14;  // of the smallest normal
  double magnitude = std::fabs(value);
  int exponent = 0;
  if (magnitude > 0) {
    std::frexp(magnitude, &exponent);  // magnitude = m * 2^exponent, m in [0.5, 1)
    exponent -= 1;  // now magnitude in [2^exponent, 2^(exponent+1))
  }
  if (magnitude == 0 || exponent < minExponent) exponent = minExponent;
  return std::ldexp(1.0, exponent - (mantissaBits - 1));
}

double roundToFloat16(double value) {
  if (std::isnan(value) || value == 0.0 || std::isinf(value)) return value;
  double magnitude = std::fabs(value);
  if (magnitude >= 65520.0) return std::copysign(std::numeric_limits<double>::infinity(), value);
  double quantum = formatQuantumAt(Arithmetic::Float16, magnitude);
  // magnitude / quantum is exact (power of two); nearbyint rounds to nearest even. A carry into
  // the next binade (2047.5 -> 2048 quanta) is still a representable binary16 value.
  double rounded = std::nearbyint(magnitude / quantum) * quantum;
  return std::copysign(rounded, value);
}

double roundToFormat(Arithmetic format, double value) {
  switch (format) {
    case Arithmetic::Float32: return double(static_cast<float>(value));
    case Arithmetic::Float16: return roundToFloat16(value);
    case Arithmetic::Fixed16_16:
    case Arithmetic::Fixed24_8: return fromRaw(format, toRaw(format, value));
  }
  return value;
}

double FormatArithmetic::add(double a, double b) const {
  if (isFixed(format)) return fromRaw(format, saturateRaw(toRaw(format, a) + toRaw(format, b)));
  return round(a + b);
}

double FormatArithmetic::sub(double a, double b) const {
  if (isFixed(format)) return fromRaw(format, saturateRaw(toRaw(format, a) - toRaw(format, b)));
  return round(a - b);
}

double FormatArithmetic::mul(double a, double b) const {
  if (isFixed(format)) {
    // |raw| < 2^31 each, so the product fits in 63 bits.
    std::int64_t product = toRaw(format, a) * toRaw(format, b);
    return fromRaw(format, saturateRaw(shiftRoundNearestEven(product, fixedFractionBits(format))));
  }
  return round(a * b);
}

double FormatArithmetic::div(double a, double b) const {
  if (isFixed(format)) {
    std::int64_t numerator = toRaw(format, a);
    std::int64_t denominator = toRaw(format, b);
    if (denominator == 0) return fromRaw(format, numerator < 0 ? kRawMin : kRawMax);
    // numerator * 2^f < 2^47: no overflow.
    std::int64_t scaled = numerator * (std::int64_t(1) << fixedFractionBits(format));
    return fromRaw(format, saturateRaw(divideRoundNearestEven(scaled, denominator)));
  }
  return round(a / b);
}

}  // namespace fdphong::reference
