# fdphong-viewer tests (label "viewer"): each case starts its own Xvfb on a free display.
# When the viewer is wanted but it or its test tools are missing, the tests do not vanish: one
# test stands in for them and fails, naming the packages (./scripts/deps installs them).
function(fdphong_viewer_tests_missing why)
  message(WARNING "viewer tests cannot run: ${why}")
  add_test(NAME viewer.missing COMMAND ${CMAKE_COMMAND} -E echo "FAILED: the viewer tests cannot run: ${why}")
  set_tests_properties(viewer.missing PROPERTIES LABELS "viewer" PASS_REGULAR_EXPRESSION "^never matches$")
endfunction()

if(NOT TARGET fdphong-viewer)
  if(FDPHONG_BUILD_VIEWER)
    fdphong_viewer_tests_missing("fdphong-viewer was not built (GLFW 3.3 libglfw3-dev, Dear ImGui libimgui-dev, libepoxy-dev)")
  endif()
  return()
endif()
find_program(FDPHONG_XVFB Xvfb)
find_program(FDPHONG_XDOTOOL xdotool)
find_package(Python3 COMPONENTS Interpreter)
if(NOT FDPHONG_XVFB OR NOT FDPHONG_XDOTOOL OR NOT Python3_Interpreter_FOUND)
  fdphong_viewer_tests_missing("they need Xvfb (xvfb), xdotool and python3")
  return()
endif()

add_executable(fdphong_viewer_pngcheck pngcheck.cpp)
target_link_libraries(fdphong_viewer_pngcheck PRIVATE fdphong_image)
fdphong_warnings(fdphong_viewer_pngcheck)

foreach(case modes views keys hot_reload bad_model no_display no_gl4 usage)
  add_test(NAME viewer.${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.py ${case} $<TARGET_FILE:fdphong-viewer>
            $<TARGET_FILE:fdphong_viewer_pngcheck> ${PROJECT_BINARY_DIR}/test-output/viewer.${case})
  set_tests_properties(viewer.${case} PROPERTIES LABELS "viewer" TIMEOUT 120)
endforeach()
# The watcher polls every half second and each step waits for frames: more room under load.
set_tests_properties(viewer.hot_reload PROPERTIES TIMEOUT 300)
