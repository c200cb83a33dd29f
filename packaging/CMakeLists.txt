# Desktop integration, documentation and packages (CPack DEB and TGZ).
set(LPG_APP_ID org.lpgnrmm.lpg)

# The desktop integration belongs to the GUI: a package without `lpg` has none (lintian:
# desktop-command-not-in-package).
if(LPG_BUILD_GUI)
    install(FILES ${LPG_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES ${LPG_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
    install(FILES ${LPG_APP_ID}.svg
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
    install(FILES ${LPG_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
            RENAME ${LPG_APP_ID}.xml)
endif()

set(LPG_CONTACT "LPG developers <lpg@example.org>")
# The date of the PROJECT_VERSION release (RFC 2822, the changelog's date): update it, and the
# entry in changelog.in, with the version.
set(LPG_RELEASE_DATE "Fri, 18 Dec 2026 12:00:00 +0000")

# The Debian copyright file (machine-readable, DEP-5), the licence text taken from LICENSE.
file(READ ${PROJECT_SOURCE_DIR}/LICENSE LPG_LICENSE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/LICENSE)
if(NOT LPG_LICENSE MATCHES "Copyright \\(c\\) ([^\n]+)\n\n(Permission is hereby granted.*)$")
    message(FATAL_ERROR "LICENSE is not the MIT licence text packaging/copyright.in expects")
endif()
set(LPG_COPYRIGHT "${CMAKE_MATCH_1}")
string(STRIP "${CMAKE_MATCH_2}" LPG_LICENSE_TEXT)
string(REPLACE "\n\n" "\n.\n" LPG_LICENSE_TEXT "${LPG_LICENSE_TEXT}")
string(REPLACE "\n" "\n " LPG_LICENSE_TEXT " ${LPG_LICENSE_TEXT}")
configure_file(copyright.in ${CMAKE_CURRENT_BINARY_DIR}/copyright @ONLY)
# The changelog of the native package (Debian names it changelog.gz).
configure_file(changelog.in ${CMAKE_CURRENT_BINARY_DIR}/changelog @ONLY)

# Man pages and the changelog are installed compressed, as Debian wants: gzip -9n (best, no
# file name or time stamp, so the package is reproducible).
find_program(LPG_GZIP gzip REQUIRED)
set(LPG_GZ_INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/lpg-cli.1 ${CMAKE_CURRENT_BINARY_DIR}/changelog)
if(LPG_BUILD_GUI)
    list(APPEND LPG_GZ_INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/lpg.1)
endif()
set(LPG_GZ_OUTPUTS "")
foreach(in IN LISTS LPG_GZ_INPUTS)
    get_filename_component(name ${in} NAME)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/gz/${name})
    add_custom_command(OUTPUT ${out}.gz
        COMMAND ${CMAKE_COMMAND} -E copy ${in} ${out}
        COMMAND ${LPG_GZIP} -9nf ${out}
        DEPENDS ${in}
        COMMENT "Compressing ${name}"
        VERBATIM)
    list(APPEND LPG_GZ_OUTPUTS ${out}.gz)
endforeach()
add_custom_target(lpg_compressed_docs ALL DEPENDS ${LPG_GZ_OUTPUTS})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gz/lpg-cli.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
if(LPG_BUILD_GUI)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gz/lpg.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/copyright ${CMAKE_CURRENT_BINARY_DIR}/gz/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/lpg)
install(FILES
            ${PROJECT_SOURCE_DIR}/README.md
            ${PROJECT_SOURCE_DIR}/LICENSE
            ${PROJECT_SOURCE_DIR}/docs/model.md
            ${PROJECT_SOURCE_DIR}/docs/machines.md
            ${PROJECT_SOURCE_DIR}/docs/machines-agri-industry.md
            ${PROJECT_SOURCE_DIR}/docs/powertrain.md
            ${PROJECT_SOURCE_DIR}/docs/cluster.md
            ${PROJECT_SOURCE_DIR}/docs/fleet.md
            ${PROJECT_SOURCE_DIR}/docs/geometry.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/lpg)
# The build tree mirrors the installed documentation, so Help → Model documentation finds it
# in both (<exe>/../share/doc/lpg).
# The pose-view pictures of the machines the documents show.
set(LPG_DOC_PICTURES
    screenshots/pose-excavator.png screenshots/pose-wheel_loader.png
    screenshots/pose-tractor.png screenshots/pose-forklift.png
    screenshots/fleet.png screenshots/fleet-week.png)
list(TRANSFORM LPG_DOC_PICTURES PREPEND ${PROJECT_SOURCE_DIR}/docs/ OUTPUT_VARIABLE LPG_DOC_PICTURE_FILES)
install(FILES ${LPG_DOC_PICTURE_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/lpg/screenshots)
foreach(doc model.md machines.md machines-agri-industry.md powertrain.md cluster.md fleet.md
        geometry.svg
        ${LPG_DOC_PICTURES})
    configure_file(${PROJECT_SOURCE_DIR}/docs/${doc} ${CMAKE_BINARY_DIR}/share/doc/lpg/${doc} COPYONLY)
endforeach()

set(CPACK_PACKAGE_NAME "lpg")
set(CPACK_PACKAGE_VENDOR "LPG developers")
set(CPACK_PACKAGE_CONTACT "${LPG_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Load Profile Generator for non-road mobile machinery")
# One line of the control file's extended description each (Debian: at most 80 columns).
string(JOIN "\n" CPACK_PACKAGE_DESCRIPTION
    "LPG turns a plan of machine tasks (boom lift, arm lower, swing, drive, wait)"
    "into load profiles: angle, velocity and acceleration of every joint and"
    "force, pressure and power at every actuator over time, for material"
    "handlers, forest forwarders, excavators, wheel loaders, tractors and"
    "forklifts. It has a Qt desktop application with live charts and a"
    "command-line runner that writes CSV reports.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGE_FILE_NAME "lpg-${PROJECT_VERSION}-Linux")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# tzdata: the fleet calendar in local time (QTimeZone reads /usr/share/zoneinfo).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n, tzdata")
set(CPACK_STRIP_FILES ON)
include(CPack)
