# Machine presets and example plans, copied to <build>/share/lpg and installed to share/lpg.
set(LPG_PRESETS
    machines/excavator_20t.json
    machines/forest_forwarder_crane.json
    machines/forklift_2_5t.json
    machines/material_handler_35t.json
    machines/tractor_120kw.json
    machines/wheel_loader_19t.json
)
set(LPG_EXAMPLES
    examples/excavator_truck_loading.lpg.json
    examples/forest_forwarder_cycle.lpg.json
    examples/forest_forwarder_listing3.lpg.json
    examples/forklift_vdi60_cycle.lpg.json
    examples/material_handler_cycle.lpg.json
    examples/material_handler_listing2.lpg.json
    examples/tractor_ploughing_pass.lpg.json
    examples/wheel_loader_v_cycle.lpg.json
)
set(LPG_POWERTRAINS
    powertrains/excavator_default.json
    powertrains/forest_forwarder_default.json
    powertrains/forklift_default.json
    powertrains/material_handler_default.json
    powertrains/tractor_default.json
    powertrains/wheel_loader_default.json
)
set(LPG_FLEETS
    fleets/example_region.lpg-fleet.json
)
set(LPG_MEASUREMENTS
    measurements/material_handler_synthetic_log.csv
    measurements/material_handler_synthetic.lpg-map.json
)
set(LPG_LISTINGS
    listings/paper_listing2.txt
    listings/paper_listing3.txt
)
foreach(f IN LISTS LPG_PRESETS LPG_EXAMPLES LPG_POWERTRAINS LPG_FLEETS LPG_MEASUREMENTS LPG_LISTINGS)
    configure_file(${f} ${LPG_BUILD_DATA_DIR}/${f} COPYONLY)
endforeach()
install(FILES ${LPG_PRESETS} DESTINATION ${LPG_INSTALL_DATA_DIR}/machines)
install(FILES ${LPG_EXAMPLES} DESTINATION ${LPG_INSTALL_DATA_DIR}/examples)
install(FILES ${LPG_LISTINGS} DESTINATION ${LPG_INSTALL_DATA_DIR}/listings)
install(FILES ${LPG_FLEETS} DESTINATION ${LPG_INSTALL_DATA_DIR}/fleets)
install(FILES ${LPG_MEASUREMENTS} DESTINATION ${LPG_INSTALL_DATA_DIR}/measurements)
install(FILES ${LPG_POWERTRAINS} DESTINATION ${LPG_INSTALL_DATA_DIR}/powertrains)
