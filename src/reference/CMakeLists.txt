# fdphong::reference: the CPU model of the paper (recursive vs forward-difference subdivision,
# operation counters for Table 1, the edge-function rasterizer in selectable arithmetic and the
# recovery scheme). No GL. See docs/paper-model.md.
add_library(fdphong_reference STATIC
  arithmetic.cpp
  subdivision.cpp
  pipeline.cpp
  rasterizer.cpp
  recovery.cpp
  stress.cpp)
add_library(fdphong::reference ALIAS fdphong_reference)
set_target_properties(fdphong_reference PROPERTIES EXPORT_NAME reference OUTPUT_NAME fdphong-reference)
target_include_directories(fdphong_reference PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fdphong_reference PUBLIC cxx_std_17)
# Only the header-only fdphong::Image type is used (renderFigure3); PNG writing stays in the tool.
target_link_libraries(fdphong_reference PUBLIC fdphong_image)
fdphong_warnings(fdphong_reference)
install(TARGETS fdphong_reference EXPORT fdphongTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
