# ctest package.deb: `make package` builds the .deb from this build tree, and
# the package is what docs/operations.md says: its files, its conffile, its
# maintainer scripts, its dependencies, and no lintian error or warning.
set(out ${BUILD_DIR}/package-check)
file(REMOVE_RECURSE ${out})
# FG_WERROR as this tree has it: make's own default (OFF) would reconfigure the tree and
# rebuild every object, which under load takes longer than the test may.
execute_process(COMMAND make -C ${SOURCE_DIR} package BUILD_DIR=${BUILD_DIR} PACKAGE_DIR=${out}
                        JOBS=2 FG_WERROR=${FG_WERROR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "make package: exit ${rc}\n${log}")
endif()
file(GLOB debs ${out}/*.deb)
list(LENGTH debs n)
if(NOT n EQUAL 1)
    message(FATAL_ERROR "make package made ${n} .deb files in ${out}: '${debs}'")
endif()
message(STATUS "package: ${debs}")

function(run out_var)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${ARGN}: exit ${rc}\n${text}${err}")
    endif()
    set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

# The file list: everything that must be there, with its owner and mode, and
# nothing under a prefix the package must not use (/usr/local, /usr/etc).
run(listing dpkg-deb -c ${debs})
foreach(entry
        "-rwxr-xr-x root/root .* ./usr/bin/firegimbal\n"
        "-rwxr-xr-x root/root .* ./usr/bin/firegimbal-sim\n"
        "-rwxr-xr-x root/root .* ./usr/bin/firegimbalctl\n"
        "-rw-r--r-- root/root .* ./lib/systemd/system/firegimbal.service\n"
        "-rw-r--r-- root/root .* ./etc/firegimbal/firegimbal.ini\n"
        " ./usr/share/man/man1/firegimbal.1.gz\n"
        " ./usr/share/man/man1/firegimbal-sim.1.gz\n"
        " ./usr/share/man/man1/firegimbalctl.1.gz\n"
        " ./usr/share/doc/firegimbal/copyright\n"
        " ./usr/share/doc/firegimbal/changelog.gz\n"
        " ./usr/share/doc/firegimbal/README.md\n"
        " ./usr/share/doc/firegimbal/operations.md\n"
        " ./usr/share/doc/firegimbal/configuration.md\n"
        " ./usr/share/firegimbal/test_smoke.jxl\n"
        " ./usr/share/lintian/overrides/firegimbal\n")
    if(NOT listing MATCHES "${entry}")
        message(FATAL_ERROR "not in the package (dpkg-deb -c): ${entry}\n${listing}")
    endif()
endforeach()
if(listing MATCHES "\\./usr/local/|\\./usr/etc/|\\./usr/lib/systemd/|_CPack_Packages")
    message(FATAL_ERROR "files under a wrong prefix:\n${listing}")
endif()

# Every file under /etc is a conffile, and the conffile is the example configuration.
run(conffiles dpkg-deb --info ${debs} conffiles)
if(NOT conffiles STREQUAL "/etc/firegimbal/firegimbal.ini\n")
    message(FATAL_ERROR "conffiles: '${conffiles}'")
endif()
string(REGEX MATCHALL "\\./etc/[^\n]*[^/]\n" etc_files "${listing}")
list(LENGTH etc_files n_etc)
if(NOT n_etc EQUAL 1)
    message(FATAL_ERROR "files under /etc that are not conffiles: ${etc_files}")
endif()
set(x ${out}/extracted)
run(ignored dpkg-deb -x ${debs} ${x})
foreach(pair "etc/firegimbal/firegimbal.ini=config/firegimbal.ini"
             "lib/systemd/system/firegimbal.service=systemd/firegimbal.service")
    string(REPLACE "=" ";" pair "${pair}")
    list(GET pair 0 packaged)
    list(GET pair 1 source)
    file(READ ${x}/${packaged} a)
    file(READ ${SOURCE_DIR}/${source} b)
    if(NOT a STREQUAL b)
        message(FATAL_ERROR "/${packaged} in the package differs from ${source}")
    endif()
endforeach()

# Maintainer scripts: there, executable, valid sh. Dependencies: adduser for the
# user, the shared libraries found by dpkg-shlibdeps (libsystemd0 for sd_notify).
run(info dpkg-deb --info ${debs})
foreach(script postinst prerm postrm)
    if(NOT info MATCHES "[0-9]+ bytes, +[0-9]+ lines +\\* +${script} +#!/bin/sh")
        message(FATAL_ERROR "maintainer script ${script} missing or not executable:\n${info}")
    endif()
    run(ignored sh -n ${SOURCE_DIR}/packaging/${script})
endforeach()
run(depends dpkg-deb --field ${debs} Depends)
foreach(dep adduser libsystemd0 libjxl0.7 libpaho-mqttpp3-1 libaravis-0.8-0)
    if(NOT depends MATCHES "(^|, )${dep}( |,|\n|$)")
        message(FATAL_ERROR "Depends lacks ${dep}: ${depends}")
    endif()
endforeach()

# lintian: no error and no warning (the overrides say why for the rest).
find_program(LINTIAN lintian REQUIRED)
execute_process(COMMAND ${LINTIAN} --fail-on error,warning ${debs}
                RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR text MATCHES "(^|\n)[EW]: ")
    message(FATAL_ERROR "lintian: exit ${rc}\n${text}${err}")
endif()
message(STATUS "lintian: no errors or warnings")
file(REMOVE_RECURSE ${out})
