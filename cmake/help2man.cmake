# Makes one man page with help2man (cmake -P; man_pages.cmake runs it at build time).
#   HELP2MAN, PROGRAM (the hsri3d executable), SUBCOMMAND (empty: the program's own page),
#   VERSION, OUTPUT, SUBCOMMANDS (comma-separated, for the main page's SEE ALSO)
# The NAME line of a subcommand's page is the description `hsri3d --help` gives it.
execute_process(COMMAND ${PROGRAM} --help OUTPUT_VARIABLE top RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --help failed (${rc})")
endif()
string(REPLACE "," ";" subcommands "${SUBCOMMANDS}")
if(SUBCOMMAND STREQUAL "")
  set(name hsri3d)
  set(help_option --help)
  # CLI11's first line: "hsri3d 0.1.0: HSRI three-dimensional crash victim simulator (...)"
  string(REGEX MATCH "^[^\n]*: ([^\n]*)" line "${top}")
  set(description "${CMAKE_MATCH_1}")
  list(TRANSFORM subcommands PREPEND ".BR hsri3d-")
  list(JOIN subcommands " (1),\n" see_also)
  set(see_also "${see_also} (1)\n")
else()
  set(name hsri3d-${SUBCOMMAND})
  set(help_option "${SUBCOMMAND} --help")
  # The SUBCOMMANDS section: "  run                         Run the simulator on a card deck"
  if(NOT top MATCHES "\n +${SUBCOMMAND} +([^\n]+)")
    message(FATAL_ERROR "`${PROGRAM} --help` does not list the subcommand ${SUBCOMMAND}")
  endif()
  set(description "${CMAKE_MATCH_1}")
  set(see_also ".BR hsri3d (1)\n")
endif()
string(STRIP "${description}" description)
set(include_file ${OUTPUT}.include)
file(WRITE ${include_file} "[SEE ALSO]\n${see_also}")
execute_process(
  COMMAND ${HELP2MAN} --no-info --section=1 "--name=${description}" "--help-option=${help_option}"
          "--version-string=${name} ${VERSION}" --include=${include_file} --output=${OUTPUT}.tmp
          ${PROGRAM}
  RESULT_VARIABLE rc)
file(REMOVE ${include_file})
if(NOT rc EQUAL 0)
  file(REMOVE ${OUTPUT}.tmp)
  message(FATAL_ERROR "help2man failed for ${name} (${rc})")
endif()
# Written whole or not at all.
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
