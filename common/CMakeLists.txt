# Each area of common/ is one library with its own CMakeLists.txt.
foreach(area config control experiment trace dds runtime service supervision components wire can canopen can_bridge live)
  add_subdirectory(${area})
endforeach()
