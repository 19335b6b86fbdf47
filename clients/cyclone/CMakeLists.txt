# contimo-cyclone: a client in C on Eclipse Cyclone DDS, proof that a DDS implementation other than Fast DDS can
# call contimod (README.md here). The types come from idl/contimo.idl through Cyclone's idlc at build time (never
# committed); no contimo library is linked. Built only when Cyclone DDS is found (CONTIMO_BUILD_CYCLONE).
enable_language(C)
# Final extensibility, as fastddsgen 2.3 writes every type (plain CDR, XCDR1). NO_TYPE_INFO: no XTypes type
# information in discovery; contimod announces none either (service/FAST-DDS-NOTES.md, "No type objects").
# --ros2: the types of contimod's ROS 2 naming mode, from idl/ros2/contimo_ros2.idl the same way.
idlc_generate(TARGET contimo_cyclone_types FILES ${CMAKE_SOURCE_DIR}/idl/contimo.idl
              DEFAULT_EXTENSIBILITY final NO_TYPE_INFO)
idlc_generate(TARGET contimo_cyclone_ros2_types FILES ${CMAKE_SOURCE_DIR}/idl/ros2/contimo_ros2.idl
              DEFAULT_EXTENSIBILITY final NO_TYPE_INFO)
add_executable(contimo-cyclone contimo_cyclone.c endpoints.c session.c ros2_session.c sample_identity.c json_out.c)
# Threads: sample_identity.c's lock (the hook runs on Cyclone's receive thread).
find_package(Threads REQUIRED)
target_link_libraries(contimo-cyclone PRIVATE contimo_cyclone_types contimo_cyclone_ros2_types CycloneDDS::ddsc
                      Threads::Threads m)
set_target_properties(contimo-cyclone PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS ON)
target_compile_options(contimo-cyclone PRIVATE -Wall -Wextra)
if(CONTIMO_WERROR)
  target_compile_options(contimo-cyclone PRIVATE -Werror)
endif()
# The loopback configuration: the source file from the build tree, the installed one after cmake --install.
set(contimo_cyclone_config ${CMAKE_CURRENT_SOURCE_DIR}/loopback.xml)
target_compile_definitions(contimo-cyclone PRIVATE CONTIMO_CYCLONE_CONFIG="file://${contimo_cyclone_config}")
install(TARGETS contimo-cyclone RUNTIME DESTINATION bin)
install(FILES loopback.xml DESTINATION share/contimo/cyclone RENAME cyclone-loopback.xml)
