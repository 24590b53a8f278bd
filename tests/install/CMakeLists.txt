# The installed package works for an outside project: docs/embedding.md's example, built with
# find_package(fdphong CONFIG) against `cmake --install` output, and run.
add_test(NAME install.embedding_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${PROJECT_BINARY_DIR}/test-output/consumer)
set_tests_properties(install.embedding_example PROPERTIES LABELS "install;gl" RUN_SERIAL TRUE)

# The same installed prefix for a host without CMake: the pkg-config files, relocated, validated
# and used by a plain `c++ $(pkg-config --cflags --libs ...)` build that renders.
add_test(NAME install.pkg_config
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_pkg_config_consumer.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${PROJECT_BINARY_DIR}/test-output/pkg-config-consumer)
set_tests_properties(install.pkg_config PROPERTIES LABELS "install;gl" RUN_SERIAL TRUE)
