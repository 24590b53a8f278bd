# Tests. Labels: unit (no GL context), gl (headless, once per backend), golden, stability,
# viewer, fuzz, install. See docs/testing.md.
find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(support)
add_subdirectory(unit)
add_subdirectory(gl)
foreach(dir cli fuzz golden install viewer bench sanitize)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
