# One folder a program; each owns its CMakeLists.txt.
file(GLOB service_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${service_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# Every program of the product is installed beside the others: servo-launch
# finds the services in its own directory.
foreach(program servo-experiment servo-launch servo-rig-sim servo-observer servo-controller
        servo-supervisor servo-recorder servoctl servo-plot servo-node servo-can-bridge
        servo-can-drive-sim servo-can servo-foxglove)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION bin)
  endif()
endforeach()
