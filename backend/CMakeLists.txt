# Each component of the backend lives in its own folder with its own CMakeLists.txt.
foreach(dir glsl spirv)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
