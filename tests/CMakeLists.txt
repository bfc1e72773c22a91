include(GoogleTest)
# One folder of tests an area; each folder owns its CMakeLists.txt.
foreach(area control config experiment trace dds runtime supervision components services mcap_node bridge plot recorder servoctl launch security style can systemd faults node shm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
