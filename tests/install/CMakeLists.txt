# The installed package works for an outside project: docs/embedding.md's example, built with
# find_package(fdphong CONFIG) against `cmake --install` output, and run.
add_test(NAME install.embedding_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${PROJECT_BINARY_DIR}/test-output/consumer)
set_tests_properties(install.embedding_example PROPERTIES LABELS "install;gl" RUN_SERIAL TRUE)
