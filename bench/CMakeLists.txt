find_package(benchmark REQUIRED)
foreach(area control trace runtime can live)
  add_subdirectory(${area})
endforeach()
