# Writes isomesh(1) from the commands' own --help, so that the two cannot
# disagree: cmake -DBIN=<folder of the executables> -DOUT=<isomesh.1>
# -DVERSION=<x.y.z> -P make_man_page.cmake. Each command's help goes in
# verbatim (a preformatted block), after NAME, SYNOPSIS and the command list.
cmake_minimum_required(VERSION 3.20)
set(commands extract labels sweep info render view bench compare scenes formats)

# The help as `isomesh ...` prints it, run by its name from BIN (so Usage: says "isomesh").
function(help out_var)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "PATH=${BIN}:$ENV{PATH}" isomesh ${ARGN} --help
    RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "isomesh ${ARGN} --help failed (${rc}): ${err}")
  endif()
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

# Text made safe for roff: backslashes as \e, minus signs as \- (so that a
# copied option is typed with ASCII hyphens), a leading . or ' escaped.
function(roff out_var text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out_var} "${text}" PARENT_SCOPE)
endfunction()

string(TIMESTAMP today "%Y-%m-%d" UTC)
help(top)
roff(top "${top}")
set(page ".TH ISOMESH 1 \"${today}\" \"isomesh ${VERSION}\" \"User Commands\"\n")
string(APPEND page ".SH NAME\nisomesh \\- turn density fields (procedural scenes, scans) into meshes, and measure them\n")
string(APPEND page ".SH SYNOPSIS\n.B isomesh\n[\\fIOPTIONS\\fR] \\fICOMMAND\\fR [\\fICOMMAND OPTIONS\\fR]\n")
string(APPEND page ".SH DESCRIPTION\nThe text below is each command's own \\fB\\-\\-help\\fR.\n.PP\n.nf\n${top}.fi\n")
string(APPEND page ".SH COMMANDS\n")
foreach(c IN LISTS commands)
  help(text ${c})
  roff(text "${text}")
  string(APPEND page ".SS isomesh ${c}\n.nf\n${text}.fi\n")
endforeach()
string(APPEND page ".SH SEE ALSO\nThe manual and the figures: docs/manual.md (the index of docs/commands/, a page per command) and docs/figures.md in the source tree.\n")
file(WRITE ${OUT}.tmp "${page}")
file(RENAME ${OUT}.tmp ${OUT})
