# Man pages (section 1) generated from each program's --help and --version by help2man, at build time and only
# when help2man is found (Debian: help2man, in deploy/setup.sh's packages); installed to share/man/man1, gzipped
# as Debian wants them, and so part of the contimo Debian package. The pages cannot drift from the programs:
# they are rebuilt whenever a program is.
find_program(CONTIMO_HELP2MAN help2man)
if(NOT CONTIMO_HELP2MAN)
  message(STATUS "help2man not found: no man pages")
  return()
endif()
find_program(CONTIMO_GZIP gzip REQUIRED)
set(contimo_man_dir ${CMAKE_BINARY_DIR}/man)
set(contimo_man_pages)
# target|one-line description (the page's NAME section)
foreach(entry "contimod|the contimo motion service daemon (DDS)"
              "contimo|kinematics of parallel continuum robots, locally or through contimod"
              "contimo-load|load tester for contimod"
              "contimo-pick-and-place|plans pick-and-place jobs through contimod"
              "contimo-gateway|HTTP API, metrics and live page for contimod"
              "contimo-cyclone|calls contimod through Eclipse Cyclone DDS")
  string(FIND "${entry}" "|" bar)
  string(SUBSTRING "${entry}" 0 ${bar} program)
  math(EXPR bar "${bar} + 1")
  string(SUBSTRING "${entry}" ${bar} -1 description)
  if(NOT TARGET ${program})
    continue()
  endif()
  set(page ${contimo_man_dir}/${program}.1)
  add_custom_command(OUTPUT ${page}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${contimo_man_dir}
    # --no-info: no "see the Texinfo manual" paragraph (these programs have none).
    COMMAND ${CONTIMO_HELP2MAN} --no-info --section=1 --name=${description} --output=${page} $<TARGET_FILE:${program}>
    COMMAND ${CONTIMO_GZIP} -9nf ${page}
    DEPENDS ${program}
    COMMENT "Man page ${program}.1"
    VERBATIM)
  list(APPEND contimo_man_pages ${page}.gz)
endforeach()
add_custom_target(contimo_man_pages ALL DEPENDS ${contimo_man_pages})
install(FILES ${contimo_man_pages} DESTINATION share/man/man1)
