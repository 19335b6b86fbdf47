add_subdirectory(contimo)
if(CONTIMO_BUILD_SERVICE)
  # DDS client library, load tool and example applications (owned by the service work).
  foreach(dir lib load)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
