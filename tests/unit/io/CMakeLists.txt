# fdphong::io unit tests (no GL): real models from Debian's assimp-testmodels, files the tests
# generate (good and bad), the project's own assets and the builtin scenes.
add_executable(fdphong_io_tests
  io_test_util.cpp
  test_gltf.cpp
  test_gltf_bad.cpp
  test_gltf_fields.cpp
  test_obj.cpp
  test_obj_numbers.cpp
  test_builtin.cpp)
target_link_libraries(fdphong_io_tests PRIVATE fdphong::io GTest::gtest_main)
target_compile_definitions(fdphong_io_tests PRIVATE
  FDPHONG_ASSIMP_MODELS="/usr/share/assimp/models"
  FDPHONG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  FDPHONG_IO_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
fdphong_warnings(fdphong_io_tests)
gtest_discover_tests(fdphong_io_tests TEST_PREFIX "io." PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
