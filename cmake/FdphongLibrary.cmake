# fdphong_add_library(TARGET EXPORT_NAME name DESCRIPTION text [STATIC]
#                     SOURCES file... [LINK_PUBLIC fdphong-target...] [PRIVATE_MODULES pkg-module...])
#
# One installed fdphong library, set up the same way for every room: the alias fdphong::<name>,
# the file libfdphong-<name> (the core, named fdphong, keeps libfdphong), include/ as its public
# headers, the project's warnings, the fdphongTargets export, and a pkg-config file named like the
# library file (fdphong.pc, fdphong-io.pc, ...) for hosts that do not use CMake.
#
# LINK_PUBLIC names other fdphong libraries; they become PUBLIC links and `Requires:` of the .pc.
# PRIVATE_MODULES names pkg-config modules of the system (egl, osmesa); each is found as the
# imported target PkgConfig::FDPHONG_<MODULE> and linked PRIVATE. A static library cannot hide
# them from its consumer's link, so there the .pc lists them in `Requires:` (a plain
# `pkg-config --libs` then links them); a shared one lists them in `Requires.private:`.
function(fdphong_add_library target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "STATIC" "EXPORT_NAME;DESCRIPTION" "SOURCES;LINK_PUBLIC;PRIVATE_MODULES")
  if(NOT arg_EXPORT_NAME OR NOT arg_DESCRIPTION OR NOT arg_SOURCES)
    message(FATAL_ERROR "fdphong_add_library(${target}): EXPORT_NAME, DESCRIPTION and SOURCES are required")
  endif()
  set(kind "")
  if(arg_STATIC)
    set(kind STATIC)
  endif()
  set(file_name fdphong-${arg_EXPORT_NAME})
  if(arg_EXPORT_NAME STREQUAL "fdphong")
    set(file_name fdphong)
  endif()

  add_library(${target} ${kind} ${arg_SOURCES})
  add_library(fdphong::${arg_EXPORT_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${arg_EXPORT_NAME} OUTPUT_NAME ${file_name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  fdphong_warnings(${target})
  install(TARGETS ${target} EXPORT fdphongTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

  set(requires "")
  foreach(dependency IN LISTS arg_LINK_PUBLIC)
    if(NOT TARGET ${dependency})
      message(FATAL_ERROR "fdphong_add_library(${target}): ${dependency} must be defined before it")
    endif()
    target_link_libraries(${target} PUBLIC ${dependency})
    get_target_property(dependency_file ${dependency} OUTPUT_NAME)
    list(APPEND requires ${dependency_file})
  endforeach()
  set(requires_private "")
  foreach(module IN LISTS arg_PRIVATE_MODULES)
    string(TOUPPER "FDPHONG_${module}" prefix)
    pkg_check_modules(${prefix} REQUIRED IMPORTED_TARGET ${module})
    target_link_libraries(${target} PRIVATE PkgConfig::${prefix})
    list(APPEND requires_private ${module})
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    list(APPEND requires ${requires_private})
    set(requires_private "")
  endif()
  _fdphong_write_pkg_config(${file_name} "${arg_DESCRIPTION}" "${requires}" "${requires_private}")
endfunction()

# The .pc file of one library, relocatable: its prefix is found from the file's own place
# (${pcfiledir}), so `cmake --install --prefix ANY` gives a working file without reconfiguring.
function(_fdphong_write_pkg_config file_name description requires requires_private)
  set(pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  file(RELATIVE_PATH pc_to_prefix /prefix/${pc_dir} /prefix)
  string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")
  set(PC_PREFIX "\${pcfiledir}/${pc_to_prefix}")
  set(PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
  set(PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
  foreach(dir PC_LIBDIR PC_INCLUDEDIR)
    if(NOT IS_ABSOLUTE "${${dir}}")
      set(${dir} "\${prefix}/${${dir}}")
    endif()
  endforeach()
  set(PC_NAME ${file_name})
  set(PC_EXTRA_LIBS "")
  if(file_name STREQUAL "fdphong")
    set(PC_EXTRA_LIBS " -lmeshoptimizer")  # the core's system library without a .pc of its own
  endif()
  set(PC_DESCRIPTION "${description}")
  set(PC_REQUIRES_LINES "")
  if(requires)
    list(JOIN requires " " joined)
    string(APPEND PC_REQUIRES_LINES "Requires: ${joined}\n")
  endif()
  if(requires_private)
    list(JOIN requires_private " " joined)
    string(APPEND PC_REQUIRES_LINES "Requires.private: ${joined}\n")
  endif()
  set(out ${PROJECT_BINARY_DIR}/pkgconfig/${file_name}.pc)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/fdphong.pc.in ${out} @ONLY)
  install(FILES ${out} DESTINATION ${pc_dir})
endfunction()
