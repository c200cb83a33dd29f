# Translations (Qt Linguist). lpg_de.ts holds every user-visible text of the application and
# of the core's messages; lrelease builds lpg_de.qm into <build>/share/lpg/translations (the
# data directory, installed to share/lpg/translations together with Qt's own qtbase_de.qm).
#
#   cmake --build build/default --target update_model_strings   # the core's data texts
#   cmake --build build/default --target lpg_ui_lupdate         # rewrites lpg_de.ts
#
# test_translations fails while lpg_de.ts has unfinished, obsolete or missing entries.
find_package(Qt6 REQUIRED COMPONENTS LinguistTools)

# The core defines machine, parameter, task and channel names as data; a generator lists them
# for lupdate (model_strings.cpp, committed, never compiled).
add_executable(extract_model_strings extract_model_strings.cpp)
target_link_libraries(extract_model_strings PRIVATE lpg::io)
lpg_set_warnings(extract_model_strings)
add_custom_target(update_model_strings
    COMMAND extract_model_strings ${CMAKE_CURRENT_SOURCE_DIR}/model_strings.cpp
    COMMENT "Writing translations/model_strings.cpp"
    VERBATIM)

set(LPG_LUPDATE_OPTIONS
    -tr-function-alias translate+=lpg::translate
    -locations none
    -no-ui-lines
    -source-language en
    -target-language de)
file(GLOB_RECURSE LPG_TR_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
    ${PROJECT_SOURCE_DIR}/app/gui/*.cpp
    ${PROJECT_SOURCE_DIR}/model/*.cpp ${PROJECT_SOURCE_DIR}/model/*.h)
list(APPEND LPG_TR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/model_strings.cpp)
set(LPG_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/lpg_de.ts)
set_source_files_properties(${LPG_TS_FILES} PROPERTIES
    OUTPUT_LOCATION ${LPG_BUILD_DATA_DIR}/translations)
qt_add_translations(lpg_ui
    TS_FILES ${LPG_TS_FILES}
    SOURCES ${LPG_TR_SOURCES}
    LUPDATE_OPTIONS ${LPG_LUPDATE_OPTIONS}
    LRELEASE_OPTIONS -silent
    QM_FILES_OUTPUT_VARIABLE LPG_QM_FILES)

# Qt's own texts (dialog buttons, context menus) in German, next to LPG's.
set(LPG_QT_TRANSLATIONS_DIR "/usr/share/qt6/translations" CACHE PATH
    "Where qtbase_*.qm are (Debian: qt6-translations-l10n)")
set(LPG_QT_QM_FILES "")
foreach(lang IN ITEMS de)
    set(qm ${LPG_QT_TRANSLATIONS_DIR}/qtbase_${lang}.qm)
    if(EXISTS ${qm})
        configure_file(${qm} ${LPG_BUILD_DATA_DIR}/translations/qtbase_${lang}.qm COPYONLY)
        list(APPEND LPG_QT_QM_FILES ${qm})
    else()
        message(WARNING "${qm} not found (install qt6-translations-l10n): the German UI shows "
                        "Qt's own buttons in English")
    endif()
endforeach()
install(FILES ${LPG_QM_FILES} ${LPG_QT_QM_FILES} DESTINATION ${LPG_INSTALL_DATA_DIR}/translations)

if(LPG_BUILD_TESTS)
    # The .ts file is complete: lupdate over today's sources (into a copy) leaves no
    # unfinished, obsolete or vanished entry, and the core's strings list is current.
    add_test(NAME test_translations
        COMMAND ${CMAKE_COMMAND}
            -DLUPDATE=$<TARGET_FILE:Qt6::lupdate>
            -DEXTRACT=$<TARGET_FILE:extract_model_strings>
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/check
            "-DOPTIONS=${LPG_LUPDATE_OPTIONS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.cmake)
    set_tests_properties(test_translations PROPERTIES
        ENVIRONMENT "LPG_DATA_DIR=${LPG_BUILD_DATA_DIR}")
endif()
