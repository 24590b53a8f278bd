# fdphong::headless: EGL surfaceless and OSMesa contexts for tests, CLI and benchmark.
# Only EGL/OSMesa symbols are called directly; GL itself is reached through getProcAddress, so
# libOpenGL is never linked and the OSMesa link-order trap cannot bite.
set(_fdphong_context_modules egl)
if(FDPHONG_WITH_OSMESA)
  list(APPEND _fdphong_context_modules osmesa)
endif()
fdphong_add_library(fdphong_headless EXPORT_NAME headless
  DESCRIPTION "fdphong headless: EGL surfaceless and OSMesa GL contexts"
  PRIVATE_MODULES ${_fdphong_context_modules}
  SOURCES headless.cpp)
if(FDPHONG_WITH_OSMESA)
  target_compile_definitions(fdphong_headless PRIVATE FDPHONG_HAVE_OSMESA=1)
endif()
set(FDPHONG_INSTALL_HEADLESS ON PARENT_SCOPE)
