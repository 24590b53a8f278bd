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
  /// Includes the host's errors an ErrorScope found pending (they are read, so kept here).
  std::string drainErrors() const;
  /// glGetError until GL_NO_ERROR, as text; nothing kept.
  std::string readErrors() const;

  mutable std::string hostErrors;  // found pending by an ErrorScope, for drainErrors()
};

namespace gl {

/// fdphong's one error policy. An operation (a draw, an upload, a capture) opens a scope; the
/// errors pending when it opens are the host's: they are logged as a warning that says so and kept
/// for Context::drainErrors(), never dropped silently and never reported as fdphong's failure.
/// raised() returns only the errors fdphong's own calls raised inside the scope.
class ErrorScope {
 public:
  ErrorScope(const Context::Impl& context, const char* operation);
  std::string raised() const { return context_.readErrors(); }

 private:
  const Context::Impl& context_;
};

}  // namespace gl

}  // namespace fdphong
