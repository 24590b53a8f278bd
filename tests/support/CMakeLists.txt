add_library(fdphong_test_support STATIC gl_fixture.cpp golden.cpp drawing.cpp host_vertex_arrays.cpp light_sets.cpp
            scene_on_gpu.cpp)
target_include_directories(fdphong_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# host_vertex_arrays uses the library's private GL wrappers, as the GL tests may (src/).
target_include_directories(fdphong_test_support PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fdphong_test_support PUBLIC fdphong fdphong_headless fdphong_io fdphong_image GTest::gtest)
target_compile_definitions(fdphong_test_support PUBLIC FDPHONG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
fdphong_warnings(fdphong_test_support)

# fdphong_add_gl_test(NAME SOURCES... [LABELS ...]): one binary, registered once per headless
# backend as <name>.egl and <name>.osmesa, labelled gl + the backend + LABELS.
function(fdphong_add_gl_test name)
  # OSMESA_FILTER: a gtest filter for the OSMesa copy, for a test whose cost is compiling programs
  # whose arithmetic is the same on both contexts (the EGL copy runs it whole).
  cmake_parse_arguments(ARG "" "OSMESA_FILTER" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE fdphong_test_support)
  # GL tests may reach into the library's private headers (src/) to test internals.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  fdphong_warnings(${name})
  set(backends egl)
  if(FDPHONG_WITH_OSMESA)
    list(APPEND backends osmesa)
  endif()
  foreach(backend IN LISTS backends)
    set(filter)
    if(backend STREQUAL "osmesa" AND ARG_OSMESA_FILTER)
      set(filter "--gtest_filter=${ARG_OSMESA_FILTER}")
    endif()
    add_test(NAME ${name}.${backend} COMMAND ${name} --backend=${backend} ${filter})
    set(environment "FDPHONG_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test-output/${name}.${backend}")
    if("golden" IN_LIST ARG_LABELS)
      # Goldens are llvmpipe images: pin Mesa's software rasteriser (and Mesa's EGL vendor under
      # glvnd) so a machine with a GPU driver reproduces them too.
      list(APPEND environment "LIBGL_ALWAYS_SOFTWARE=1" "GALLIUM_DRIVER=llvmpipe"
           "__EGL_VENDOR_LIBRARY_FILENAMES=/usr/share/glvnd/egl_vendor.d/50_mesa.json")
    endif()
    set_tests_properties(${name}.${backend} PROPERTIES LABELS "gl;${backend};${ARG_LABELS}"
      ENVIRONMENT "${environment}")
  endforeach()
endfunction()
