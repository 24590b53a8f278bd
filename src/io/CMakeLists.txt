# fdphong::io: glTF (tinygltf) and OBJ (tinyobjloader) loaders, builtin scenes. No GL.
add_library(fdphong_io
  scene.cpp
  builtin.cpp
  gltf.cpp
  obj.cpp)
add_library(fdphong::io ALIAS fdphong_io)
set_target_properties(fdphong_io PROPERTIES EXPORT_NAME io OUTPUT_NAME fdphong-io)
target_include_directories(fdphong_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Public headers of io use fdphong's value types (MeshData, Material, Mat4); the math and mesh
# validation code lives in the core library.
target_link_libraries(fdphong_io PUBLIC fdphong fdphong_image)
fdphong_warnings(fdphong_io)
install(TARGETS fdphong_io EXPORT fdphongTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
