# ctest service.unit: systemd-analyze accepts systemd/firegimbal.service without
# a single warning, and its exposure stays at or below THRESHOLD.
# `verify` checks that ExecStart's program exists, so the check runs on a copy
# whose ExecStart names the program just built (nothing else is changed);
# --man=no because the man page is installed by the package, not here.
find_program(ANALYZE systemd-analyze)
if(NOT ANALYZE)
    message("SKIP: systemd-analyze not found (Debian package systemd; scripts/install-deps.sh)")
    return()  # exit code 0 would be a pass: the caller maps this message to a skip
endif()
file(READ ${UNIT} unit)
string(REPLACE "ExecStart=/usr/bin/firegimbal " "ExecStart=${PROGRAM} " copy "${unit}")
if(copy STREQUAL unit)
    message(FATAL_ERROR "${UNIT}: no 'ExecStart=/usr/bin/firegimbal ' line")
endif()
set(checked ${WORK_DIR}/firegimbal.service)
file(MAKE_DIRECTORY ${WORK_DIR})
file(WRITE ${checked} "${copy}")
execute_process(COMMAND ${ANALYZE} verify --man=no ${checked}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out STREQUAL "")
    message(FATAL_ERROR "systemd-analyze verify: exit ${rc}:\n${out}")
endif()
execute_process(COMMAND ${ANALYZE} security --offline=yes --threshold=${THRESHOLD} ${checked}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCH "Overall exposure level for firegimbal.service: [0-9.]+" score "${out}")
if(NOT rc EQUAL 0 OR score STREQUAL "")
    message(FATAL_ERROR "systemd-analyze security: exit ${rc} (threshold ${THRESHOLD}):\n${out}")
endif()
message(STATUS "${score} (threshold ${THRESHOLD})")
