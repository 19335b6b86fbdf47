# The systemd unit for contimod (deploy/systemd/contimod.service.in), installed to lib/systemd/system of the
# prefix (/usr/lib/systemd/system in the Debian package). ExecStart names the installed contimod, so the unit is
# written at install time, when the prefix (cmake --install --prefix, or CPack's /usr) is known.
install(CODE "
  set(CONTIMO_BINDIR \"\${CMAKE_INSTALL_PREFIX}/bin\")
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/deploy/systemd/contimod.service.in\"
                 \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/contimod.service\" @ONLY)
  message(STATUS \"Installing: \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/systemd/system/contimod.service\")
" COMPONENT runtime)
