# bench.quick: fdphong-bench --quick runs to a temporary directory and writes the CSV and JSON
# with the expected columns and rows (no timing assertions: see docs/benchmarks.md).
if(TARGET fdphong-bench)
  add_test(NAME bench.quick
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:fdphong-bench> -DOUT=${PROJECT_BINARY_DIR}/test-output/bench.quick
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_quick.cmake)
  set_tests_properties(bench.quick PROPERTIES LABELS "bench;gl" TIMEOUT 600)
endif()

# bench.lean_peer: the lean peers against fdphong's Phong and Gouraud with every light kind, a
# texture and a two-sided material (lean_peer_test.cpp). EGL only, as the peers themselves.
if(TARGET fdphong_bench_lean)
  add_executable(fdphong_bench_lean_test lean_peer_test.cpp)
  target_link_libraries(fdphong_bench_lean_test PRIVATE fdphong_bench_lean fdphong_test_support)
  fdphong_warnings(fdphong_bench_lean_test)
  add_test(NAME bench.lean_peer COMMAND fdphong_bench_lean_test --backend=egl)
  set_tests_properties(bench.lean_peer PROPERTIES LABELS "bench;gl;egl"
    ENVIRONMENT "FDPHONG_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test-output/bench.lean_peer")
endif()

# bench.level_oracle: fdphong-bench --level-oracle's curve against brute force over every choice of
# levels, and its error model against the images (level_oracle_test.cpp).
if(TARGET fdphong_bench_oracle)
  add_executable(fdphong_bench_oracle_test level_oracle_test.cpp)
  target_link_libraries(fdphong_bench_oracle_test PRIVATE fdphong_bench_oracle fdphong_test_support)
  fdphong_warnings(fdphong_bench_oracle_test)
  add_test(NAME bench.level_oracle COMMAND fdphong_bench_oracle_test --backend=egl)
  set_tests_properties(bench.level_oracle PROPERTIES LABELS "bench;gl;egl"
    ENVIRONMENT "FDPHONG_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test-output/bench.level_oracle")
endif()
