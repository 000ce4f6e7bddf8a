# ctest sanitizer.logs.clear / sanitizer.logs.empty (a fixture around every test of a
# sanitizer build). The test presets (CMakePresets.json) set log_path= in ASAN_OPTIONS,
# UBSAN_OPTIONS and TSAN_OPTIONS, so every instrumented process writes its reports to
# <log_path>.<pid>: the daemon, the simulator and firegimbalctl the tests start, whose
# stderr a passing test never shows, as well as the test programs themselves.
#   cmake -DMODE=clear -P sanitizer_logs.cmake   before the tests: no old report counts
#   cmake -DMODE=check -P sanitizer_logs.cmake   after them: fails, printing each report
# Without a log_path (plain ctest, no preset) reports go to stderr and both do nothing.

set(prefixes "")
foreach(var ASAN_OPTIONS UBSAN_OPTIONS TSAN_OPTIONS)
    if("$ENV{${var}}" MATCHES "(^|:)log_path=([^:]+)")
        list(APPEND prefixes "${CMAKE_MATCH_2}")
    endif()
endforeach()

set(reports "")
foreach(prefix ${prefixes})
    get_filename_component(dir "${prefix}" DIRECTORY)
    file(MAKE_DIRECTORY "${dir}")
    file(GLOB found "${prefix}.*")
    list(APPEND reports ${found})
endforeach()

if(MODE STREQUAL "clear")
    if(reports)
        file(REMOVE ${reports})
    endif()
elseif(MODE STREQUAL "check")
    list(LENGTH reports count)
    if(count GREATER 0)
        foreach(report ${reports})
            file(READ "${report}" text)
            message("==== ${report}\n${text}")
        endforeach()
        message(FATAL_ERROR "${count} sanitizer report(s) above (files kept). A report in "
                            "our code is a bug to fix; third-party code: tests/sanitizers/*.supp")
    endif()
    message("no sanitizer reports in: ${prefixes}")
else()
    message(FATAL_ERROR "MODE must be clear or check, not '${MODE}'")
endif()
