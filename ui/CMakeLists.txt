# lpg::ui — the desktop application as a library (Tiled's src/tiled): the document, its undo
# commands, the item models and widgets. app/gui/main.cpp only constructs the main window, so
# the tests in tests/ui drive the same widgets.
add_library(lpg_ui STATIC
    actuatorcolours.cpp actuatorcolours.h
    autosave.cpp autosave.h
    actuatorsummarymodel.cpp actuatorsummarymodel.h
    boxtablemodel.cpp boxtablemodel.h
    charts/chartbackend.h
    charts/chartdata.cpp charts/chartdata.h
    charts/chartexport.cpp charts/chartexport.h
    charts/charthost.h
    charts/chartlayout.cpp charts/chartlayout.h
    charts/chartmouse.cpp charts/chartmouse.h
    charts/chartoverlay.cpp charts/chartoverlay.h
    charts/chartpanel.cpp charts/chartpanel.h
    charts/chartstack.cpp charts/chartstack.h
    charts/qtchartsbackend.cpp
    charts/seriesvisibility.cpp charts/seriesvisibility.h
    charts/timewindow.cpp charts/timewindow.h
    checkmessagemodel.cpp checkmessagemodel.h
    checkpanel.cpp checkpanel.h
    coretranslation.cpp coretranslation.h
    documentfiles.cpp documentfiles.h
    fleet/fleetdocument.cpp fleet/fleetdocument.h
    fleet/fleetloadchart.cpp fleet/fleetloadchart.h
    fleet/fleetmixmodel.cpp fleet/fleetmixmodel.h
    fleet/fleettablemodel.cpp fleet/fleettablemodel.h
    fleet/fleetwindow.cpp fleet/fleetwindow.h
    ensemblepanel.cpp ensemblepanel.h
    ensembleplot.cpp ensembleplot.h
    ensembletablemodel.cpp ensembletablemodel.h
    inserttaskscommand.cpp inserttaskscommand.h
    helpwindows.cpp helpwindows.h
    language.cpp language.h
    ledgermodel.cpp ledgermodel.h
    machineeditor.cpp machineeditor.h
    machinevariant.cpp machinevariant.h
    machineparameterdelegate.cpp machineparameterdelegate.h
    machineparametermodel.cpp machineparametermodel.h
    mainwindow.cpp mainwindow.h
    movetaskscommand.cpp movetaskscommand.h
    plandocument.cpp plandocument.h
    planeditor.cpp planeditor.h
    plantabledelegate.cpp plantabledelegate.h
    plantablemodel.cpp plantablemodel.h
    plansettingsdialog.cpp plansettingsdialog.h
    poseview.cpp poseview.h
    powertrainpanel.cpp powertrainpanel.h
    powertrainparameterdelegate.cpp powertrainparameterdelegate.h
    powertrainparametermodel.cpp powertrainparametermodel.h
    powertrainvariants.cpp powertrainvariants.h
    quantityspinbox.cpp quantityspinbox.h
    preferences.cpp preferences.h
    removetaskscommand.cpp removetaskscommand.h
    reportexport.cpp reportexport.h
    reportexporter.cpp reportexporter.h
    reportpdf.cpp reportpdf.h
    sankeylayout.cpp sankeylayout.h
    sankeyview.cpp sankeyview.h
    setmachinecommand.cpp setmachinecommand.h
    setpowertraincommand.cpp setpowertraincommand.h
    setsettingscommand.cpp setsettingscommand.h
    setvariabilitycommand.cpp setvariabilitycommand.h
    settaskcommand.cpp settaskcommand.h
    startedit.cpp startedit.h
    summarypanel.cpp summarypanel.h
    taskparameterspanel.cpp taskparameterspanel.h
    taskclipboard.cpp taskclipboard.h
    taskdefaults.cpp taskdefaults.h
    taskselector.cpp taskselector.h
    taskselectormodel.cpp taskselectormodel.h
    undocommands.h
    units.cpp units.h
    varianttable.cpp varianttable.h
    varianttablemodel.cpp varianttablemodel.h
)
add_library(lpg::ui ALIAS lpg_ui)
target_include_directories(lpg_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(lpg_ui PUBLIC cxx_std_20)
target_link_libraries(lpg_ui PUBLIC lpg::io Qt6::Widgets Qt6::Concurrent)
# Qt Charts only for ui/charts/qtchartsbackend.cpp (the one seam to Qt Graphs); Qt Svg for the
# SVG chart and energy-flow export.
target_link_libraries(lpg_ui PRIVATE Qt6::Charts Qt6::Svg)
target_compile_definitions(lpg_ui PRIVATE LPG_VERSION="${PROJECT_VERSION}")
lpg_set_warnings(lpg_ui)
lpg_qt_defines(lpg_ui)
