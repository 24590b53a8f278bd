# The classifier of sanitizer reports that scripts/sanitize relies on, on synthetic reports.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME sanitize.classify_reports
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/classify_reports_test.py)
set_tests_properties(sanitize.classify_reports PROPERTIES LABELS "unit")
