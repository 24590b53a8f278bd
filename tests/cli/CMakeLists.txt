if(TARGET fdphong-render)
  foreach(backend egl osmesa)
    if(backend STREQUAL "osmesa" AND NOT FDPHONG_WITH_OSMESA)
      continue()
    endif()
    add_test(NAME cli.render.${backend}
      COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.py $<TARGET_FILE:fdphong-render> ${backend}
              ${PROJECT_BINARY_DIR}/test-output/cli.${backend})
    set_tests_properties(cli.render.${backend} PROPERTIES LABELS "gl;cli;${backend}")
  endforeach()
endif()
