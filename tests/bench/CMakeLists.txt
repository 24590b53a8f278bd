# bench.quick: fdphong-bench --quick runs to a temporary directory and writes the CSV and JSON
# with the expected columns and rows (no timing assertions: see docs/benchmarks.md).
if(TARGET fdphong-bench)
  add_test(NAME bench.quick
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:fdphong-bench> -DOUT=${PROJECT_BINARY_DIR}/test-output/bench.quick
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_quick.cmake)
  set_tests_properties(bench.quick PROPERTIES LABELS "bench;gl" TIMEOUT 600)
endif()

# fdphong_add_bench_gl_test(TEST EXECUTABLE SOURCE LIBRARY): a GL test of one of the bench's own
# libraries, on EGL only (the bench draws through libepoxy, which does not know OSMesa); skipped
# where the bench is not built.
function(fdphong_add_bench_gl_test test executable source library)
  if(NOT TARGET ${library})
    return()
  endif()
  add_executable(${executable} ${source})
  target_link_libraries(${executable} PRIVATE ${library} fdphong_test_support)
  fdphong_warnings(${executable})
  add_test(NAME ${test} COMMAND ${executable} --backend=egl)
  set_tests_properties(${test} PROPERTIES LABELS "bench;gl;egl"
    ENVIRONMENT "FDPHONG_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test-output/${test}")
endfunction()

# bench.lean_peer: the lean peers against fdphong's Phong and Gouraud with every light kind, a
# texture and a two-sided material (lean_peer_test.cpp). EGL only, as the peers themselves.
fdphong_add_bench_gl_test(bench.lean_peer fdphong_bench_lean_test lean_peer_test.cpp fdphong_bench_lean)

# bench.level_oracle: fdphong-bench --level-oracle's curve against brute force over every choice of
# levels, and its error model against the images (level_oracle_test.cpp).
fdphong_add_bench_gl_test(bench.level_oracle fdphong_bench_oracle_test level_oracle_test.cpp fdphong_bench_oracle)

# bench.compare_modes: bench/compare-modes on one builtin mesh with --baseline the same build (its
# JSON and lines; the baseline renders exactly auto's image). No timing asserted.
if(TARGET fdphong-render)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  add_test(NAME bench.compare_modes
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/compare_modes_test.py
            ${PROJECT_SOURCE_DIR}/bench/compare-modes $<TARGET_FILE:fdphong-render>)
  set_tests_properties(bench.compare_modes PROPERTIES LABELS "bench;gl" TIMEOUT 300)
endif()
