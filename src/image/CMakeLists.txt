# fdphong::image: Image PNG I/O and error metrics. No GL.
pkg_check_modules(FDPHONG_STB REQUIRED IMPORTED_TARGET stb)
add_library(fdphong_image
  image_io.cpp
  metrics.cpp)
add_library(fdphong::image ALIAS fdphong_image)
set_target_properties(fdphong_image PROPERTIES EXPORT_NAME image OUTPUT_NAME fdphong-image)
target_include_directories(fdphong_image PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fdphong_image PRIVATE $<BUILD_INTERFACE:PkgConfig::FDPHONG_STB>)
fdphong_warnings(fdphong_image)
install(TARGETS fdphong_image EXPORT fdphongTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
