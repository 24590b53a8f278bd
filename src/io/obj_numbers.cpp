#include "obj_numbers.hpp"

#include <cfloat>
#include <charconv>
#include <climits>
#include <cmath>
#include <string_view>
#include <system_error>

namespace fdphong::io::detail {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isSpace(char c) { return c == ' ' || c == '\t'; }  // tinyobjloader's IS_SPACE

// The decimal grammar tinyobjloader's own parser reads, with at least one digit everywhere one is
// needed: [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits]. On success `magnitude` is the
// decimal exponent of the leading non-zero digit (123.4e5 -> 7), LONG_MIN when every digit is 0;
// it tells an overflow from an underflow when the value is outside the double range.
bool decimalSyntax(std::string_view t, long& magnitude) {
  std::size_t i = 0;
  const std::size_t n = t.size();
  if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
  const std::size_t intBegin = i;
  while (i < n && isDigit(t[i])) ++i;
  const std::size_t intEnd = i;
  std::size_t fracBegin = i, fracEnd = i;
  if (i < n && t[i] == '.') {
    fracBegin = ++i;
    while (i < n && isDigit(t[i])) ++i;
    fracEnd = i;
  }
  if (intEnd == intBegin && fracEnd == fracBegin) return false;
  long exponent = 0;
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    bool negative = false;
    if (i < n && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
    const std::size_t expBegin = i;
    for (; i < n && isDigit(t[i]); ++i)
      if (exponent < 100000000) exponent = exponent * 10 + (t[i] - '0');
    if (i == expBegin) return false;
    if (negative) exponent = -exponent;
  }
  if (i != n) return false;
  magnitude = LONG_MIN;
  for (std::size_t k = intBegin; k < intEnd && magnitude == LONG_MIN; ++k)
    if (t[k] != '0') magnitude = long(intEnd - k) - 1 + exponent;
  for (std::size_t k = fracBegin; k < fracEnd && magnitude == LONG_MIN; ++k)
    if (t[k] != '0') magnitude = -long(k - fracBegin) - 1 + exponent;
  return true;
}

bool namesNonFinite(std::string_view t) {
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.remove_prefix(1);
  std::string s(t);
  for (char& c : s) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s == "nan" || s == "inf" || s == "infinity" || s.rfind("nan(", 0) == 0;
}

// Reads one number token completely. Returns the problem, empty when `value` holds it.
// std::from_chars is strtod's grammar without strtod's dependence on the C locale (a program that
// set LC_NUMERIC to a decimal comma would otherwise fail every "0.5"); its result is correctly
// rounded. The syntax check before it keeps out what tinyobjloader would read differently (hex,
// nan, inf).
std::string readNumber(std::string_view token, double& value) {
  const std::string quoted = "\"" + std::string(token) + "\"";
  long magnitude = 0;
  if (!decimalSyntax(token, magnitude))
    return quoted + (namesNonFinite(token) ? " is not a finite number" : " is not a number");
  std::string_view body = token;
  if (body[0] == '+') body.remove_prefix(1);
  auto r = std::from_chars(body.data(), body.data() + body.size(), value);
  if (r.ec == std::errc::result_out_of_range) {
    if (magnitude > 0) return quoted + " is not a finite number";
    value = body[0] == '-' ? -0.0 : 0.0;  // below the smallest double: rounds to zero, as in any conversion
    return {};
  }
  if (r.ec != std::errc() || r.ptr != body.data() + body.size()) return quoted + " is not a number";
  if (!std::isfinite(value)) return quoted + " is not a finite number";
  if (std::fabs(value) > double(FLT_MAX))
    return quoted +
           " is outside the float range (positions, normals and texture coordinates are floats, at most 3.4e38)";
  return {};
}

// One index of a face corner: [+-] digits, not 0, within int (tinyobjloader reads it with atoi).
bool readIndex(std::string_view s, std::size_t& i, long long& value) {
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  const std::size_t begin = i;
  value = 0;
  for (; i < s.size() && isDigit(s[i]); ++i)
    if (value <= INT_MAX) value = value * 10 + (s[i] - '0');
  if (negative) value = -value;
  return i > begin;
}

// v, v/vt, v//vn or v/vt/vn.
std::string checkCorner(std::string_view c) {
  const std::string quoted = "\"" + std::string(c) + "\"";
  const std::string notCorner = quoted + " is not a face corner (v, v/vt, v//vn or v/vt/vn with integer indices)";
  long long values[3] = {0, 0, 0};
  int count = 0;
  std::size_t i = 0;
  if (!readIndex(c, i, values[count++])) return notCorner;
  if (i < c.size()) {
    if (c[i++] != '/') return notCorner;
    if (i < c.size() && c[i] == '/') {
      ++i;  // v//vn
      if (!readIndex(c, i, values[count++]) || i != c.size()) return notCorner;
    } else {
      if (!readIndex(c, i, values[count++])) return notCorner;
      if (i < c.size()) {
        if (c[i++] != '/' || !readIndex(c, i, values[count++]) || i != c.size()) return notCorner;
      }
    }
  }
  for (int k = 0; k < count; ++k) {
    if (values[k] == 0)
      return quoted + " uses index 0; OBJ indices start at 1 (negative ones count back from the last)";
    if (values[k] > INT_MAX || values[k] < -INT_MAX) return quoted + " has an index out of range";
  }
  return {};
}

}  // namespace

std::string readObjNumbers(const std::string& text, const std::string& file, ObjNumbers& out) {
  out = ObjNumbers{};
  std::vector<std::string_view> tokens;
  std::size_t pos = 0, lineNumber = 0;
  const std::size_t n = text.size();
  while (pos < n) {
    // Lines end at \n, \r\n or a lone \r, as tinyobjloader's safeGetline splits them.
    std::size_t end = pos;
    while (end < n && text[end] != '\n' && text[end] != '\r') ++end;
    std::string_view line(text.data() + pos, end - pos);
    ++lineNumber;
    pos = end;
    if (pos < n) pos += (text[pos] == '\r' && pos + 1 < n && text[pos + 1] == '\n') ? 2 : 1;

    std::size_t s = 0;
    while (s < line.size() && isSpace(line[s])) ++s;
    line.remove_prefix(s);
    enum class Kind { Position, Normal, TexCoord, Face } kind;
    std::size_t skip;
    if (line.size() >= 2 && line[0] == 'v' && isSpace(line[1]))
      kind = Kind::Position, skip = 2;
    else if (line.size() >= 3 && line[0] == 'v' && line[1] == 'n' && isSpace(line[2]))
      kind = Kind::Normal, skip = 3;
    else if (line.size() >= 3 && line[0] == 'v' && line[1] == 't' && isSpace(line[2]))
      kind = Kind::TexCoord, skip = 3;
    else if (line.size() >= 2 && line[0] == 'f' && isSpace(line[1]))
      kind = Kind::Face, skip = 2;
    else
      continue;
    line.remove_prefix(skip);

    // Tokens are separated by spaces and tabs. On v, vn and vt lines a token starting with '#'
    // begins a comment (tinyobjloader stops reading there too); on f lines it is a bad corner.
    tokens.clear();
    for (std::size_t i = 0; i < line.size();) {
      while (i < line.size() && isSpace(line[i])) ++i;
      std::size_t b = i;
      while (i < line.size() && !isSpace(line[i])) ++i;
      if (i == b) break;
      if (kind != Kind::Face && line[b] == '#') break;
      tokens.push_back(line.substr(b, i - b));
    }
    auto fail = [&](const std::string& why) { return file + ":" + std::to_string(lineNumber) + ": " + why; };

    if (kind == Kind::Face) {
      for (std::string_view corner : tokens) {
        std::string e = checkCorner(corner);
        if (!e.empty()) return fail(e);
      }
      continue;
    }
    double values[6];
    std::size_t count = 0;
    for (std::string_view token : tokens) {
      double v = 0;
      std::string e = readNumber(token, v);
      if (!e.empty()) return fail(e);
      if (count < 6) values[count] = v;
      ++count;
    }
    const std::string has = "; this one has " + std::to_string(count);
    switch (kind) {
      case Kind::Position:
        if (count != 3 && count != 4 && count != 6)
          return fail("a v line needs 3 numbers (x y z), 4 (x y z w) or 6 (x y z r g b)" + has);
        out.positions.insert(out.positions.end(), {values[0], values[1], values[2]});
        break;
      case Kind::Normal:
        if (count != 3) return fail("a vn line needs 3 numbers (x y z)" + has);
        ++out.normalLines;
        break;
      case Kind::TexCoord:
        if (count != 2 && count != 3) return fail("a vt line needs 2 numbers (u v) or 3 (u v w)" + has);
        ++out.texCoordLines;
        break;
      case Kind::Face: break;
    }
  }
  return {};
}

}  // namespace fdphong::io::detail
