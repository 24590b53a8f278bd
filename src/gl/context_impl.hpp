// Context::Impl: the function table and capabilities every fdphong object of one context shares.
#pragma once

#include "gl/functions.hpp"

#include <fdphong/context.hpp>

namespace fdphong {

struct Context::Impl {
  gl::Functions gl;
  ContextInfo info;
  ContextOptions options;
  int debugErrors = 0;

  void log(LogLevel level, std::string_view message) const {
    if (options.log) options.log(level, message);
  }
  /// GL errors raised since the last call, as text ("GL_INVALID_ENUM, ..."); empty when none.
  std::string drainErrors() const;
};

}  // namespace fdphong
