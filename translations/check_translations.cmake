# test_translations: fails when translations/lpg_de.ts is not complete for today's sources.
#  1. model_strings.cpp is what extract_model_strings writes now;
#  2. lupdate over the sources, into a copy of lpg_de.ts, leaves no entry unfinished,
#     obsolete or vanished (a new or changed text is unfinished; a removed one vanished).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

execute_process(COMMAND ${EXTRACT} ${WORK_DIR}/model_strings.cpp RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "extract_model_strings failed (${rc})")
endif()
file(READ ${WORK_DIR}/model_strings.cpp fresh)
file(READ ${SOURCE_DIR}/translations/model_strings.cpp committed)
if(NOT fresh STREQUAL committed)
    message(FATAL_ERROR "translations/model_strings.cpp is out of date: build the target "
                        "update_model_strings, then lpg_ui_lupdate, and translate the new entries")
endif()

file(GLOB_RECURSE sources
    ${SOURCE_DIR}/ui/*.cpp ${SOURCE_DIR}/ui/*.h ${SOURCE_DIR}/app/gui/*.cpp
    ${SOURCE_DIR}/model/*.cpp ${SOURCE_DIR}/model/*.h)
list(APPEND sources ${SOURCE_DIR}/translations/model_strings.cpp)
list(JOIN sources "\n" list_text)
file(WRITE ${WORK_DIR}/sources.lst "${list_text}\n")
configure_file(${SOURCE_DIR}/translations/lpg_de.ts ${WORK_DIR}/lpg_de.ts COPYONLY)
execute_process(COMMAND ${LUPDATE} @${WORK_DIR}/sources.lst ${OPTIONS} -ts ${WORK_DIR}/lpg_de.ts
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "lupdate failed (${rc}):\n${out}\n${err}")
endif()

# Read whole (file(STRINGS) would split at ';' and non-ASCII bytes); count the markers and
# name the first sources.
file(READ ${WORK_DIR}/lpg_de.ts ts)
string(REGEX MATCHALL "type=\"(unfinished|obsolete|vanished)\"" markers "${ts}")
list(LENGTH markers count)
if(count GREATER 0)
    string(REGEX MATCHALL "<source>[^<]*</source>[^<]*(<comment>[^<]*</comment>[^<]*)?<translation type=\"(unfinished|obsolete|vanished)\""
           entries "${ts}")
    set(problems "")
    set(shown 0)
    foreach(e IN LISTS entries)
        if(shown LESS 40)
            string(REGEX REPLACE "^<source>([^<]*)</source>.*type=\"([a-z]+)\"$" "  \\2: \\1" line "${e}")
            string(APPEND problems "${line}\n")
            math(EXPR shown "${shown} + 1")
        endif()
    endforeach()
    message(FATAL_ERROR "translations/lpg_de.ts: ${count} entries not finished or no longer in "
                        "the sources (first 40):\n${problems}Run the target lpg_ui_lupdate and "
                        "translate them in Linguist.")
endif()
message(STATUS "lpg_de.ts complete")
