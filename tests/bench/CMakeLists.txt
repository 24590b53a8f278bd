# bench.quick: fdphong-bench --quick runs to a temporary directory and writes the CSV and JSON
# with the expected columns and rows (no timing assertions: see docs/benchmarks.md).
if(TARGET fdphong-bench)
  add_test(NAME bench.quick
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:fdphong-bench> -DOUT=${PROJECT_BINARY_DIR}/test-output/bench.quick
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_quick.cmake)
  set_tests_properties(bench.quick PROPERTIES LABELS "bench;gl" TIMEOUT 600)
endif()
