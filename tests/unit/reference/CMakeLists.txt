# Unit tests of fdphong::reference (no GL) and of the fdphong-ref tool. ctest names: reference.*
add_executable(fdphong_reference_tests
  arithmetic_test.cpp
  subdivision_test.cpp
  pipeline_test.cpp
  rasterizer_test.cpp
  recovery_test.cpp
  stress_test.cpp)
target_link_libraries(fdphong_reference_tests PRIVATE fdphong::reference GTest::gtest_main)
fdphong_warnings(fdphong_reference_tests)
gtest_discover_tests(fdphong_reference_tests TEST_PREFIX "reference." PROPERTIES LABELS unit)

if(TARGET fdphong-ref)
  set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_tool.cmake)
  set(_out ${PROJECT_BINARY_DIR}/test-output/reference)
  add_test(NAME reference.tool.table1_json
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:fdphong-ref> -DMODE=table1 -DOUT=${_out} -P ${_check})
  add_test(NAME reference.tool.stress
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:fdphong-ref> -DMODE=stress -DOUT=${_out} -P ${_check})
  add_test(NAME reference.tool.usage
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:fdphong-ref> -DMODE=usage -DOUT=${_out} -P ${_check})
  set_tests_properties(reference.tool.table1_json reference.tool.stress reference.tool.usage
    PROPERTIES LABELS unit)
  set_tests_properties(reference.tool.stress PROPERTIES TIMEOUT 120)
  # table1 --gpu: the GPU's counts per patch beside the CPU's, on a headless context (label gl).
  set(_backends egl)
  if(FDPHONG_WITH_OSMESA)
    list(APPEND _backends osmesa)
  endif()
  foreach(_backend IN LISTS _backends)
    add_test(NAME reference.table1_gpu.${_backend}
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:fdphong-ref> -DMODE=table1_gpu -DBACKEND=${_backend} -DOUT=${_out}
              -P ${_check})
    set_tests_properties(reference.table1_gpu.${_backend} PROPERTIES LABELS "gl;${_backend}" TIMEOUT 120)
  endforeach()
endif()
