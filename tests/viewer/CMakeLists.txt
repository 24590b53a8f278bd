# fdphong-viewer tests (label "viewer"): each case starts its own Xvfb on a free display.
if(NOT TARGET fdphong-viewer)
  return()
endif()
find_program(FDPHONG_XVFB Xvfb)
find_program(FDPHONG_XDOTOOL xdotool)
find_package(Python3 COMPONENTS Interpreter)
if(NOT FDPHONG_XVFB OR NOT FDPHONG_XDOTOOL OR NOT Python3_Interpreter_FOUND)
  message(WARNING "viewer tests are not added: they need Xvfb (xvfb), xdotool and python3")
  return()
endif()

add_executable(fdphong_viewer_pngcheck pngcheck.cpp)
target_link_libraries(fdphong_viewer_pngcheck PRIVATE fdphong_image)
fdphong_warnings(fdphong_viewer_pngcheck)

foreach(case modes views keys bad_model no_display no_gl4 usage)
  add_test(NAME viewer.${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.py ${case} $<TARGET_FILE:fdphong-viewer>
            $<TARGET_FILE:fdphong_viewer_pngcheck> ${PROJECT_BINARY_DIR}/test-output/viewer.${case})
  set_tests_properties(viewer.${case} PROPERTIES LABELS "viewer" TIMEOUT 120)
endforeach()
