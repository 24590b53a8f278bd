# fdphong-bench: run time against error for every mode and peer (issue 9, docs/benchmarks.md).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
# The CPU recursive and lean peers draw with programs of their own; libepoxy is their loader on fdphong's
# context (never plain libGL symbols: see docs/field-notes on mixing libraries).
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

# shaders/include/lighting.glsl compiled as C++ (cpu_lighting.cpp), from the library's copies of
# the snippets with `out` parameters rewritten (src/CMakeLists.txt, FDPHONG_GLSL_AS_CPP_DIR).
set(_mirror ${FDPHONG_GLSL_AS_CPP_DIR})

# The commit the binary was built from (the bench also asks git at run time).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse HEAD
                OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _git)
if(NOT _git EQUAL 0)
  set(_commit unknown)
endif()

# The lean peers apart, so that tests/bench can check them against the library with other light
# kinds and materials than the sweep's.
add_library(fdphong_bench_lean STATIC lean_peer.cpp lean_shaders.cpp epoxy_program.cpp)
target_include_directories(fdphong_bench_lean PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fdphong_bench_lean PUBLIC fdphong_toolkit PRIVATE PkgConfig::EPOXY)
fdphong_warnings(fdphong_bench_lean)

# The plan and the level oracle apart, so that tests/bench can check the oracle against brute force.
add_library(fdphong_bench_oracle STATIC sweep.cpp level_oracle.cpp)
target_include_directories(fdphong_bench_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fdphong_bench_oracle PUBLIC fdphong_toolkit PRIVATE fdphong_bench_lean PkgConfig::EPOXY glm::glm)
fdphong_warnings(fdphong_bench_oracle)

add_executable(fdphong-bench main.cpp runner.cpp cpu_recursive.cpp cpu_lighting.cpp machine.cpp report_files.cpp)
# src: shading/glsl_as_cpp.hpp (the shim that compiles GLSL snippets as C++) and the renderer's
# light packing (shading/frame_block.hpp), so the CPU peer lights exactly what the GPU lights.
target_include_directories(fdphong-bench PRIVATE ${_mirror} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(fdphong-bench PRIVATE
  FDPHONG_BENCH_BUILD_COMMIT="${_commit}" FDPHONG_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fdphong-bench PRIVATE fdphong_bench_oracle fdphong_bench_lean fdphong_toolkit fdphong_headless fdphong_reference
                      CLI11::CLI11 nlohmann_json::nlohmann_json glm::glm PkgConfig::EPOXY)
fdphong_warnings(fdphong-bench)
install(TARGETS fdphong-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
