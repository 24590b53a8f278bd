# Command-line tools. Each lives in its own folder.
add_subdirectory(common)
foreach(tool render bench ref assetgen)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
