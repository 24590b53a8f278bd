add_executable(fdphong_shader_variants shader_variants.cpp)
target_link_libraries(fdphong_shader_variants PRIVATE fdphong)
target_include_directories(fdphong_shader_variants PRIVATE ${PROJECT_SOURCE_DIR}/src)
fdphong_warnings(fdphong_shader_variants)
add_test(NAME core.shaders_validate_with_glslang
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validate_shaders.sh $<TARGET_FILE:fdphong_shader_variants>
          ${PROJECT_BINARY_DIR}/test-output/shader-variants)
set_tests_properties(core.shaders_validate_with_glslang PROPERTIES LABELS unit)

add_executable(fdphong_core_unit core_unit_test.cpp frame_budget_test.cpp auto_choice_test.cpp)
target_link_libraries(fdphong_core_unit PRIVATE fdphong fdphong_image GTest::gtest_main)
target_include_directories(fdphong_core_unit PRIVATE ${PROJECT_SOURCE_DIR}/src)
fdphong_warnings(fdphong_core_unit)
gtest_discover_tests(fdphong_core_unit TEST_PREFIX core. PROPERTIES LABELS unit)

find_package(glm CONFIG REQUIRED)
add_executable(fdphong_levels_mirror levels_mirror_test.cpp)
target_link_libraries(fdphong_levels_mirror PRIVATE glm::glm GTest::gtest_main)
# src: shading/glsl_as_cpp.hpp and shader_interface.hpp (the shim and the shared constants the
# mirror compiles the GLSL with); include: the value types shader_interface.hpp names.
target_include_directories(fdphong_levels_mirror PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/src
                                                   ${PROJECT_SOURCE_DIR}/include)
fdphong_warnings(fdphong_levels_mirror)
gtest_discover_tests(fdphong_levels_mirror TEST_PREFIX core. PROPERTIES LABELS unit)
