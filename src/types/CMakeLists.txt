# fdphong::types: the value types' code (Vec/Mat4 operations, MeshData checks). No GL: the core
# and fdphong::io both build on it, so the loaders need not link the GL core.
fdphong_add_library(fdphong_types EXPORT_NAME types
  DESCRIPTION "fdphong value types: Vec3/Mat4 operations and MeshData checks (no GL)"
  SOURCES
    math.cpp
    mesh_data.cpp)
