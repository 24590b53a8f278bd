# Unit tests: no GL context. Each room of the code has its own folder.
foreach(room core image io reference)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
