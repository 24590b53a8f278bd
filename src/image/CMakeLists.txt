# fdphong::image: Image PNG I/O and error metrics. No GL.
pkg_check_modules(FDPHONG_STB REQUIRED IMPORTED_TARGET stb)
fdphong_add_library(fdphong_image EXPORT_NAME image
  DESCRIPTION "fdphong images: PNG read and write, error metrics (no GL)"
  SOURCES
    image_io.cpp
    metrics.cpp)
# stb's implementation is compiled into image_io.cpp: stb is needed at build time only, so the
# installed package asks nothing of it.
target_link_libraries(fdphong_image PRIVATE $<BUILD_INTERFACE:PkgConfig::FDPHONG_STB>)
