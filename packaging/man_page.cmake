# cmake -DDYNCOMIC=EXE -DHELP2MAN=help2man -DOUTPUT=dyncomic.1 -P man_page.cmake
# The man page from the command's --help, each command's --help in a
# COMMANDS section, so the page says what the command does, no more, no less.
set(include ${OUTPUT}.h2m)
file(WRITE ${include} "[COMMANDS]\n")
foreach(command info poses tree comic timebar demo)
  execute_process(COMMAND ${DYNCOMIC} ${command} --help OUTPUT_VARIABLE help
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${DYNCOMIC} ${command} --help failed")
  endif()
  # roff: a line starting with a dot or quote would be a request.
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" help "${help}")
  file(APPEND ${include} ".SS dyncomic ${command}\n.nf\n${help}.fi\n")
endforeach()
file(APPEND ${include} "[FILES]\n.TP\n.I ../share/dyncomic\n"
     "beside the executable: the shipped layouts, templates, fonts and example motion.\n"
     "[ENVIRONMENT]\n.TP\n.B DYNCOMIC_DATA_DIR\n"
     "a folder of layouts/, templates/ and fonts/ searched first.\n"
     ".TP\n.B SOURCE_DATE_EPOCH\n"
     "the date written into documents (seconds since 1970); else the motion file's.\n")
execute_process(
  COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
          --name "dynamic comics from 3D skeletal animation" --include ${include}
          --output ${OUTPUT} ${DYNCOMIC}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man failed")
endif()
