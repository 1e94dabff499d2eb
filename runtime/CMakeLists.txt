# Each component of the runtime lives in its own folder with its own CMakeLists.txt.
foreach(dir io texture interpreter geometry scene vulkan compare fuzz pow api)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
