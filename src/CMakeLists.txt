# fdphong::fdphong: the core library (GL plumbing, the shading modes, embedded shaders).

# Shader files, listed (no GLOB): embedded into the library at build time.
set(FDPHONG_SHADER_FILES
  include/frame.glsl
  include/attributes.glsl
  include/subdivision_corner.glsl
  include/lighting.glsl
  include/output.glsl
  include/forward_difference.glsl
  include/patch_filter.glsl
  include/levels.glsl
  include/sampled_needs.glsl
  include/emit_vertex.glsl
  phong.vert
  phong.frag
  gouraud.vert
  colour.frag
  subdivision.vert
  subdivision.tesc
  subdivision.tese
  conventional.vert
  conventional.tesc
  conventional.tese
  mixed.vert
  quadratic.vert
  include/quadratic.glsl
  mixed.geom
  mixed.frag
  quadratic.geom
  quadratic.frag)
set(FDPHONG_SHADER_FILES ${FDPHONG_SHADER_FILES} PARENT_SCOPE)
set(_shader_paths "")
foreach(f IN LISTS FDPHONG_SHADER_FILES)
  list(APPEND _shader_paths ${PROJECT_SOURCE_DIR}/shaders/${f})
endforeach()
set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.cpp)
add_custom_command(OUTPUT ${_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_embedded} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/shaders
          "-DFILES=${FDPHONG_SHADER_FILES}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${_shader_paths} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders/ into fdphong"
  VERBATIM)

fdphong_add_library(fdphong EXPORT_NAME fdphong
  DESCRIPTION "fdphong: Phong shading approximated by forward-difference subdivision in GL tessellation shaders"
  LINK_PUBLIC fdphong_types fdphong_image
  SOURCES
  gl/functions.cpp
  gl/context.cpp
  gl/program.cpp
  gl/shader_program.cpp
  gl/state_guard.cpp
  gl/offscreen.cpp
  shading/auto_mode.cpp
  shading/batching.cpp
  shading/capture.cpp
  shading/draw_execute.cpp
  shading/draw_programs.cpp
  shading/cluster_draw.cpp
  shading/cluster_build.cpp
  shading/creases.cpp
  shading/clusters.cpp
  shading/config.cpp
  shading/frame_budget.cpp
  shading/frame_block.cpp
  shading/mesh.cpp
  shading/patch_levels.cpp
  shading/program_cache.cpp
  shading/renderer.cpp
  shading/statistics_queries.cpp
  ${_embedded})
target_include_directories(fdphong PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The control stage's level functions compiled as C++ (shading/patch_levels.cpp, through
# shading/glsl_as_cpp.hpp): the snippets copied into the build tree with GLSL's `out T name`
# parameters as `T& name`, everything else the very text the GPU compiles; regenerated when one
# changes. The bench's CPU lighting reads the same copies (FDPHONG_GLSL_AS_CPP_DIR).
set(FDPHONG_GLSL_AS_CPP_DIR ${CMAKE_CURRENT_BINARY_DIR}/glsl_as_cpp)
set(FDPHONG_GLSL_AS_CPP_DIR ${FDPHONG_GLSL_AS_CPP_DIR} PARENT_SCOPE)
foreach(f frame.glsl forward_difference.glsl levels.glsl lighting.glsl sampled_needs.glsl)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/include/${f})
  file(READ ${PROJECT_SOURCE_DIR}/shaders/include/${f} _text)
  string(REGEX REPLACE "([(,][ \n]*)out ([A-Za-z0-9_]+) " "\\1\\2& " _text "${_text}")
  file(WRITE ${FDPHONG_GLSL_AS_CPP_DIR}/${f}.tmp "${_text}")
  configure_file(${FDPHONG_GLSL_AS_CPP_DIR}/${f}.tmp ${FDPHONG_GLSL_AS_CPP_DIR}/${f} COPYONLY)
endforeach()
# glm is header-only and used in that one source file: its headers at build time, nothing for a
# consumer of the installed library to find.
find_package(glm CONFIG REQUIRED)
get_target_property(_glm_include glm::glm INTERFACE_INCLUDE_DIRECTORIES)
list(REMOVE_ITEM _glm_include /usr/include)  # a system directory named again breaks #include_next
# Auto mode lights thousands of samples a frame through it: optimised as far as the result stays
# the GPU's arithmetic (no fast-math: -fno-math-errno only lets sqrt inline).
set_source_files_properties(shading/patch_levels.cpp PROPERTIES
  INCLUDE_DIRECTORIES "${FDPHONG_GLSL_AS_CPP_DIR};${_glm_include}"
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-O3;-fno-math-errno>")
# The cluster tier's CPU bounds take levels.glsl's constants and region functions the same way.
set_source_files_properties(shading/clusters.cpp PROPERTIES
  INCLUDE_DIRECTORIES "${FDPHONG_GLSL_AS_CPP_DIR};${_glm_include}")
# A shared library of the system (no pkg-config file in Debian): a consumer of the static core links
# it too (fdphongConfig.cmake finds it; fdphong.pc lists -lmeshoptimizer).
target_link_libraries(fdphong PRIVATE meshoptimizer::meshoptimizer)
