# Desktop integration, documentation and packages (CPack DEB and TGZ).
set(LPG_APP_ID org.lpgnrmm.lpg)

install(FILES ${LPG_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${LPG_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${LPG_APP_ID}.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${LPG_APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME ${LPG_APP_ID}.xml)
install(FILES lpg-cli.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES
            ${PROJECT_SOURCE_DIR}/README.md
            ${PROJECT_SOURCE_DIR}/LICENSE
            ${PROJECT_SOURCE_DIR}/docs/model.md
            ${PROJECT_SOURCE_DIR}/docs/machines.md
            ${PROJECT_SOURCE_DIR}/docs/machines-agri-industry.md
            ${PROJECT_SOURCE_DIR}/docs/geometry.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/lpg)
# The build tree mirrors the installed documentation, so Help → Model documentation finds it
# in both (<exe>/../share/doc/lpg).
# The pose-view pictures of the machines the documents show.
set(LPG_DOC_PICTURES
    screenshots/pose-excavator.png screenshots/pose-wheel_loader.png
    screenshots/pose-tractor.png screenshots/pose-forklift.png)
list(TRANSFORM LPG_DOC_PICTURES PREPEND ${PROJECT_SOURCE_DIR}/docs/ OUTPUT_VARIABLE LPG_DOC_PICTURE_FILES)
install(FILES ${LPG_DOC_PICTURE_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/lpg/screenshots)
foreach(doc model.md machines.md machines-agri-industry.md geometry.svg ${LPG_DOC_PICTURES})
    configure_file(${PROJECT_SOURCE_DIR}/docs/${doc} ${CMAKE_BINARY_DIR}/share/doc/lpg/${doc} COPYONLY)
endforeach()

set(CPACK_PACKAGE_NAME "lpg")
set(CPACK_PACKAGE_VENDOR "LPG developers")
set(CPACK_PACKAGE_CONTACT "LPG developers <lpg@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Load Profile Generator for non-road mobile machinery")
set(CPACK_PACKAGE_DESCRIPTION
    "LPG turns a plan of machine tasks (boom lift, arm lower, swing, drive, wait) into load profiles: angle, velocity and acceleration of every joint and force, pressure and power at every actuator over time, for material handlers, forest forwarders, excavators, wheel loaders, tractors and forklifts. It has a Qt desktop application with live charts and a command-line runner that writes CSV reports.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGE_FILE_NAME "lpg-${PROJECT_VERSION}-Linux")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_PRIORITY "optional")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")
set(CPACK_STRIP_FILES ON)
include(CPack)
