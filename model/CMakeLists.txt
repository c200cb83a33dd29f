# lpg::model — the computation core: plain C++20 + Eigen, no Qt.
add_library(lpg_model STATIC
    core/civil.h
    core/fastmath.cpp core/fastmath.h
    core/memory.cpp core/memory.h
    core/messages.cpp core/messages.h
    core/numberformat.cpp core/numberformat.h
    core/parallel.h
    core/simd.cpp core/simd.h
    core/suggest.cpp core/suggest.h
    core/text.cpp core/text.h
    fleet/fleet.cpp fleet/fleet.h
    fleet/scenario.cpp fleet/scenario.h
    json/jsonparser.cpp json/jsonparser.h
    json/jsonvalue.cpp json/jsonvalue.h
    json/jsonwriter.cpp json/jsonwriter.h
    measure/compare.cpp measure/compare.h
    measure/derive.cpp measure/derive.h
    measure/logmap.cpp measure/logmap.h
    measure/logreader.cpp measure/logreader.h
    machines/boomarmcrane.cpp machines/boomarmcrane.h
    machines/boomarmmechanics.cpp
    machines/excavator.cpp machines/excavator.h
    machines/excavatormechanics.cpp
    machines/forestforwarder.cpp
    machines/forklift.cpp machines/forklift.h
    machines/forkliftmechanics.cpp
    machines/machine.cpp machines/machine.h
    machines/machinebase.h
    machines/machinejson.cpp machines/machinejson.h
    machines/machinetypes.cpp machines/machinetypes.h
    machines/materialhandler.cpp
    machines/parameters.cpp machines/parameters.h
    machines/parts/binding.cpp machines/parts/binding.h
    machines/parts/bucket.cpp machines/parts/bucket.h
    machines/parts/channels.cpp machines/parts/channels.h
    machines/parts/cylinder.cpp machines/parts/cylinder.h
    machines/parts/drive.cpp machines/parts/drive.h
    machines/parts/events.cpp machines/parts/events.h
    machines/parts/geometry.h
    machines/parts/hitch.cpp machines/parts/hitch.h
    machines/parts/hydraulics.cpp machines/parts/hydraulics.h
    machines/parts/payload.h
    machines/parts/pto.cpp machines/parts/pto.h
    machines/parts/swing.cpp machines/parts/swing.h
    machines/parts/taskparams.cpp machines/parts/taskparams.h
    machines/tractor.cpp machines/tractor.h
    machines/tractormechanics.cpp
    machines/wheelloader.cpp machines/wheelloader.h
    machines/wheelloadermechanics.cpp
    motion/motionprofile.cpp motion/motionprofile.h
    plan/listingimport.cpp plan/listingimport.h
    powertrain/components.cpp powertrain/components.h
    powertrain/nrtc.cpp powertrain/nrtc.h
    powertrain/powertrain.cpp powertrain/powertrain.h
    powertrain/powertrainconfig.cpp powertrain/powertrainconfig.h
    powertrain/powertrainjson.cpp powertrain/powertrainjson.h
    powertrain/variantkernel.cpp powertrain/variantkernel.h
    powertrain/variantmodel.cpp powertrain/variantmodel.h
    plan/plan.h
    plan/planjson.cpp plan/planjson.h
    plan/planvalidator.cpp plan/planvalidator.h
    plan/tasktsv.cpp plan/tasktsv.h
    profile/channel.h
    profile/compute.cpp profile/compute.h
    profile/decimate.cpp profile/decimate.h
    profile/profile.cpp profile/profile.h
    profile/profilequery.cpp profile/profilequery.h
    profile/summary.cpp profile/summary.h
    profile/summaryfields.cpp profile/summaryfields.h
    schedule/scheduler.cpp schedule/scheduler.h
    variability/ensemble.cpp variability/ensemble.h
    variability/variability.cpp variability/variability.h
)
add_library(lpg::model ALIAS lpg_model)
target_include_directories(lpg_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(lpg_model PUBLIC cxx_std_20)
target_link_libraries(lpg_model PUBLIC Eigen3::Eigen Threads::Threads)
set_target_properties(lpg_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
lpg_set_warnings(lpg_model)
# The per-sample loops are written to vectorize: -O3, and no FP traps or errno (so compares
# become selects and sqrt stays inline). Neither flag reorders arithmetic or changes results.
target_compile_options(lpg_model PRIVATE
    $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-trapping-math -fno-math-errno)
# The powertrain's column passes sum their samples inside the loops: the vectorizer may
# reassociate those sums (lanes), and must not turn the clearing loops into memset calls. The
# sums are then the same for any thread count, and may differ from another CPU's in the last bit.
# (-fno-tree-loop-distribute-patterns is GCC's; clang, of the fuzz preset, does not know it.)
set_source_files_properties(powertrain/variantkernel.cpp PROPERTIES COMPILE_OPTIONS
    "-fassociative-math;-fno-signed-zeros;$<$<CXX_COMPILER_ID:GNU>:-fno-tree-loop-distribute-patterns>")

# lpg::io — files, data directory, CSV/JSON on disk. The only part of model/ that uses QtCore.
add_library(lpg_io STATIC
    io/csvwriter.cpp io/csvwriter.h
    io/ensemblewriter.cpp io/ensemblewriter.h
    io/files.cpp io/files.h
    io/fleetio.cpp io/fleetio.h
    io/library.cpp io/library.h
    io/summarywriter.cpp io/summarywriter.h
)
add_library(lpg::io ALIAS lpg_io)
target_link_libraries(lpg_io PUBLIC lpg::model Qt6::Core)
target_compile_definitions(lpg_io PRIVATE
    LPG_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/lpg")
set_target_properties(lpg_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
lpg_set_warnings(lpg_io)
lpg_qt_defines(lpg_io)
