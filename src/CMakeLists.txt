# The engine: pure computation, no file I/O.

# Below everything else: ids, time, Result, checks, CPU features. Headers only, and no include
# from any other folder of the project.
add_library(medea_common INTERFACE)
target_include_directories(medea_common INTERFACE ${PROJECT_SOURCE_DIR}/src)

add_library(medea_numeric STATIC
  numeric/det_math.cpp
  numeric/random_stream.cpp
  numeric/tanh_array.cpp
  numeric/angle_arrays.cpp
)
medea_target_defaults(medea_numeric)
target_link_libraries(medea_numeric PUBLIC medea_common)

add_library(medea_geometry STATIC
  geometry/ray_cast.cpp
)
medea_target_defaults(medea_geometry)
target_link_libraries(medea_geometry PUBLIC medea_common)

# Scenario text <-> ScenarioSpec. Parses text handed to it; the caller reads files.
add_library(medea_scenario STATIC
  scenario/scenario_keys.cpp
  scenario/scenario_parse.cpp
  scenario/scenario_text.cpp
  scenario/toml_describe.cpp
)
medea_target_defaults(medea_scenario)
target_link_libraries(medea_scenario PUBLIC medea_common tomlplusplus::tomlplusplus fmt::fmt)

add_library(medea_engine STATIC
  engine/adaptation.cpp
  engine/broadcast_filter.cpp
  engine/capsule_grid.cpp
  engine/cell_set.cpp
  engine/controller.cpp
  engine/coverage_map.cpp
  engine/event_queue.cpp
  engine/food_field.cpp
  engine/food_rules.cpp
  engine/genome_list.cpp
  engine/genome_store.cpp
  engine/list_restore.cpp
  engine/medea_adaptation.cpp
  engine/model_state.cpp
  engine/motion.cpp
  engine/neighbour_snapshot.cpp
  engine/one_plus_one.cpp
  engine/one_plus_one_table.cpp
  engine/reality_gap.cpp
  engine/robot_table.cpp
  engine/sensors.cpp
  engine/simulation.cpp
  engine/simulation_broadcasts.cpp
  engine/simulation_lifetimes.cpp
  engine/simulation_moves.cpp
  engine/simulation_rows.cpp
  engine/simulation_steps.cpp
  engine/spatial_grid.cpp
  engine/storage_order.cpp
  engine/speed_caches.cpp
  engine/state_codec.cpp
  engine/state_digest.cpp
  engine/world.cpp
)
medea_target_defaults(medea_engine)
target_compile_definitions(medea_engine PUBLIC MEDEA_ENGINE_VERSION="${MEDEA_ENGINE_VERSION}")
if(MEDEA_SENSING_4_LANES_ONLY)
  target_compile_definitions(medea_engine PRIVATE MEDEA_SENSING_4_LANES_ONLY)
endif()
# The engine sends events through the vocabulary (events/event.h, event_sink.h), which sits below
# it: the vocabulary links and includes nothing of the engine.
target_link_libraries(medea_engine
  PUBLIC medea_common medea_numeric medea_geometry medea_event_vocabulary fmt::fmt)
