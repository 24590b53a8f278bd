# fdphong-ref: the CPU model of the paper on the command line (Table 1 from counters, the
# numerical-stability stress with a Fig. 3-like PNG). GL only for table1 --gpu (headless context).
find_package(nlohmann_json 3 REQUIRED)
add_executable(fdphong-ref main.cpp gpu_counts.cpp)
target_link_libraries(fdphong-ref PRIVATE fdphong::reference fdphong::image fdphong::fdphong fdphong::headless
  nlohmann_json::nlohmann_json)
fdphong_warnings(fdphong-ref)
install(TARGETS fdphong-ref RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
