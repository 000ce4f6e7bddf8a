# The Debian package: `make package` (cpack -G DEB in the build tree) and
# docs/operations.md "Install, upgrade and the service".
#
# Two kinds of install rules:
#   - man pages and docs go with every install (`cmake --install`, relative to
#     the prefix), next to the programs;
#   - the systemd unit and /etc/firegimbal/firegimbal.ini have absolute
#     destinations that only make sense in the package: they are component
#     `deb`, EXCLUDE_FROM_ALL, so `cmake --install build --prefix X` never
#     writes to the host's /etc or /lib; CPack installs both components.

# Man pages: the version filled in, compressed as Debian wants them (gzip -9n:
# no name or time stamp, so the bytes do not change from build to build).
set(FG_MAN_PAGES firegimbal firegimbal-sim firegimbalctl)
set(FG_MAN_OUTPUTS)
foreach(page ${FG_MAN_PAGES})
    set(src ${PROJECT_SOURCE_DIR}/man/${page}.1)
    set(out ${PROJECT_BINARY_DIR}/man/${page}.1)
    configure_file(${src} ${out} @ONLY)
    add_custom_command(OUTPUT ${out}.gz COMMAND gzip -9nf -k ${out} DEPENDS ${out}
                       COMMENT "man page ${page}.1.gz")
    list(APPEND FG_MAN_OUTPUTS ${out}.gz)
endforeach()
add_custom_target(fg_man_pages ALL DEPENDS ${FG_MAN_OUTPUTS})
install(FILES ${FG_MAN_OUTPUTS} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

set(FG_CHANGELOG_GZ ${PROJECT_BINARY_DIR}/packaging/changelog.gz)
configure_file(${PROJECT_SOURCE_DIR}/packaging/changelog ${PROJECT_BINARY_DIR}/packaging/changelog
               COPYONLY)
add_custom_command(OUTPUT ${FG_CHANGELOG_GZ}
                   COMMAND gzip -9nf -k ${PROJECT_BINARY_DIR}/packaging/changelog
                   DEPENDS ${PROJECT_BINARY_DIR}/packaging/changelog)
add_custom_target(fg_changelog ALL DEPENDS ${FG_CHANGELOG_GZ})
file(GLOB FG_DOCS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${FG_DOCS} ${PROJECT_SOURCE_DIR}/packaging/copyright
              ${FG_CHANGELOG_GZ}
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

install(FILES ${PROJECT_SOURCE_DIR}/systemd/firegimbal.service
        DESTINATION /lib/systemd/system COMPONENT deb EXCLUDE_FROM_ALL)
install(FILES ${PROJECT_SOURCE_DIR}/config/firegimbal.ini
        DESTINATION /etc/firegimbal COMPONENT deb EXCLUDE_FROM_ALL)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/lintian-overrides
        DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides RENAME firegimbal
        COMPONENT deb EXCLUDE_FROM_ALL)

# `make package` builds what the package holds (the programs, man pages) itself;
# CPack's preinstall step must not build the whole test suite first.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME firegimbal)
set(CPACK_PACKAGE_VENDOR "firegimbal")
set(CPACK_PACKAGE_CONTACT "firegimbal maintainers <maintainers@users.noreply.firegimbal.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "wildfire-watch tower daemon: gimbal sweep, capture, JPEG XL, MQTT")
# CPack puts the summary first and indents these lines; an empty line is a paragraph break.
set(CPACK_PACKAGE_DESCRIPTION
    "firegimbal sweeps a tower's pan gimbal through its headings over the motor
controller's serial port, triggers up to four GigE or USB3 Vision cameras,
encodes each frame to JPEG XL, writes it atomically and announces it over
MQTT for a ground station's smoke detection. It runs unattended as a
systemd service with a watchdog.

The package holds the daemon (firegimbal), a simulated motor controller
(firegimbal-sim) and the operator's MQTT command-line tool (firegimbalctl).")
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/packaging/postinst ${PROJECT_SOURCE_DIR}/packaging/prerm
    ${PROJECT_SOURCE_DIR}/packaging/postrm ${PROJECT_SOURCE_DIR}/packaging/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
# /usr for the programs; DESTDIR so the absolute /etc and /lib rules land in the package.
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
# Both components in the one package (`deb` is left out of a plain install).
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};${PROJECT_NAME};ALL;/"
                                 "${PROJECT_BINARY_DIR};${PROJECT_NAME};deb;/")
include(CPack)
