# Each area of common/ is one library with its own CMakeLists.txt.
foreach(area config control experiment trace dds runtime service supervision components wire can canopen can_bridge live)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
