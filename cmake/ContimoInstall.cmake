# The SDK: `cmake --install` puts the libraries, their public headers, the IDL and a CMake package in the prefix,
# so an application outside this tree writes find_package(contimo 0.2 CONFIG REQUIRED) and links contimo::client
# (or contimo::solver and a feature library for in-process solving). examples/consumer/ is such an application.
# Everything here is the install component "dev" (the contimo-dev Debian package, cmake/ContimoPackage.cmake);
# the programs and data are "runtime", the default component set in the top-level CMakeLists.txt.
include(CMakePackageConfigHelpers)

# Exported as contimo::<name>, the names the tree's own aliases use. Only what this configuration built.
set(contimo_sdk_targets)
foreach(pair solver:solver trajectory:trajectory kinetostatic:kinetostatic workspace:workspace
             constrained_types:constrained_types constrained:constrained calibration:calibration
             idl:idl wire:wire client:client)
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 name)
  if(TARGET contimo_${name})
    set_target_properties(contimo_${name} PROPERTIES EXPORT_NAME ${name})
    list(APPEND contimo_sdk_targets contimo_${name})
  endif()
endforeach()
install(TARGETS ${contimo_sdk_targets} EXPORT contimoTargets
        ARCHIVE DESTINATION lib COMPONENT dev LIBRARY DESTINATION lib COMPONENT dev INCLUDES DESTINATION include)

# Public headers: one include/ tree (contimo/, contimo_idl/, contimo_wire/, contimo_client/).
install(DIRECTORY solver/include/ DESTINATION include COMPONENT dev)
foreach(dir trajectory kinetostatic constrained calibration)
  if(TARGET contimo_${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/solver/${dir}/include)
    install(DIRECTORY solver/${dir}/include/ DESTINATION include COMPONENT dev)
  endif()
endforeach()
if(TARGET contimo_client)
  install(DIRECTORY idl/include/ idl/wire/include/ clients/lib/include/ DESTINATION include COMPONENT dev)
  set(contimo_gen_dir ${CMAKE_BINARY_DIR}/idl/generated)  # idl/CMakeLists.txt generates there
  install(FILES ${contimo_gen_dir}/contimo.h ${contimo_gen_dir}/contimoPubSubTypes.h
                ${contimo_gen_dir}/contimo_ros2.h ${contimo_gen_dir}/contimo_ros2PubSubTypes.h
          DESTINATION include/contimo_idl/generated COMPONENT dev)
  # The wire contract, for applications that generate their own types (another DDS vendor: clients/cyclone/).
  install(FILES idl/contimo.idl idl/ros2/contimo_ros2.idl DESTINATION share/contimo/idl COMPONENT dev)
  # The ROS 2 interface package of contimod --ros2 (idl/ros2/README.md): .msg, .srv, package.xml, CMakeLists.txt.
  install(DIRECTORY idl/ros2/contimo DESTINATION share/contimo/ros2 COMPONENT dev)
endif()

set(contimo_cmake_dir lib/cmake/contimo)
install(EXPORT contimoTargets NAMESPACE contimo:: FILE contimoTargets.cmake DESTINATION ${contimo_cmake_dir} COMPONENT dev)
if(TARGET contimo_constrained)
  set(CONTIMO_SDK_HAS_CONSTRAINED ON)
else()
  set(CONTIMO_SDK_HAS_CONSTRAINED OFF)
endif()
if(TARGET contimo_calibration)
  set(CONTIMO_SDK_HAS_CALIBRATION ON)
else()
  set(CONTIMO_SDK_HAS_CALIBRATION OFF)
endif()
if(TARGET contimo_client)
  set(CONTIMO_SDK_HAS_CLIENT ON)
else()
  set(CONTIMO_SDK_HAS_CLIENT OFF)
endif()
configure_package_config_file(cmake/contimoConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/contimoConfig.cmake
                              INSTALL_DESTINATION ${contimo_cmake_dir})
# 0.x: a minor release may change the API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/contimoConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/contimoConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/contimoConfigVersion.cmake
        DESTINATION ${contimo_cmake_dir} COMPONENT dev)
