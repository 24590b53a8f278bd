# fdphong-assetgen: writes the small models in assets/ from fdphong::io's generators.
add_executable(fdphong-assetgen assetgen.cpp)
target_link_libraries(fdphong-assetgen PRIVATE fdphong::io)
fdphong_warnings(fdphong-assetgen)
