# Everything that consumes events: live from the engine or from a log.

add_library(medea_replay STATIC
  event_text.cpp
  indicators.cpp
)
medea_target_defaults(medea_replay)
target_link_libraries(medea_replay PUBLIC medea_event_vocabulary fmt::fmt)

# The replayer: dump, verify (re-runs the engine) and diff, over the log library.
add_library(medea_replayer STATIC
  divergence.cpp
  diff.cpp
  diff_report.cpp
  dump.cpp
  rerun.cpp
  verify.cpp
  verify_stretches.cpp
  weight_names.cpp
)
medea_target_defaults(medea_replayer)
target_link_libraries(medea_replayer
  PUBLIC medea_replay medea_log medea_engine medea_scenario fmt::fmt)

# Post-mortem genealogy: lineage tables, MRCA, exports, relatedness, and the battle experiment
# (which re-runs the engine, on std::thread workers).
find_package(Threads REQUIRED)
add_library(medea_genealogy STATIC
  battle.cpp
  genealogy_summary.cpp
  genealogy_table.cpp
  mrca.cpp
  phylogeny_export.cpp
  relatedness.cpp
)
medea_target_defaults(medea_genealogy)
target_link_libraries(medea_genealogy
  PUBLIC medea_log medea_engine medea_scenario medea_event_vocabulary fmt::fmt Threads::Threads)

# Genome space's linear algebra, the one user of Eigen. Eigen's explicit SIMD would change the
# order of the eigensolver's sums between builds; without it every build runs the same scalar
# operations (genome_space.h). Eigen stays a private detail: no header of ours includes it.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(medea_genome_space STATIC genome_space.cpp)
medea_target_defaults(medea_genome_space)
target_compile_definitions(medea_genome_space PRIVATE EIGEN_DONT_VECTORIZE)
target_link_libraries(medea_genome_space PUBLIC medea_common PRIVATE Eigen3::Eigen)

# Analyses of a re-run's poses and genomes: consensus classes (medea consensus), genome space
# (medea genomes --pca) and tracks over time (medea track).
add_library(medea_analysis STATIC
  consensus.cpp
  consensus_run.cpp
  genome_clusters.cpp
  genome_space_run.cpp
  swarm_sampler.cpp
  track.cpp
  track_csv.cpp
)
medea_target_defaults(medea_analysis)
target_link_libraries(medea_analysis
  PUBLIC medea_replayer medea_replay medea_engine medea_genome_space fmt::fmt)

# The replay page and stills (medea view, medea frame): a re-run recorded frame by frame, with
# the viewer's page (viewer/, bundled by the build) compiled in, and genome clusters from the
# analyses.
set(MEDEA_PAGE_TEMPLATE_CPP ${CMAKE_CURRENT_BINARY_DIR}/viewer_page_template.cpp)
add_custom_command(
  OUTPUT ${MEDEA_PAGE_TEMPLATE_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${MEDEA_VIEWER_BUNDLE} -DOUTPUT=${MEDEA_PAGE_TEMPLATE_CPP}
          -DFUNCTION=medea::ViewerPageTemplate -DHEADER=replay/view_page.h
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${MEDEA_VIEWER_BUNDLE} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake medea_viewer_bundle
  COMMENT "Embedding the viewer's page")
add_library(medea_view STATIC
  frame_svg.cpp
  json_writer.cpp
  lineage_branches.cpp
  page_blobs.cpp
  view.cpp
  view_page.cpp
  view_palette.cpp
  view_recording.cpp
  ${MEDEA_PAGE_TEMPLATE_CPP}
)
medea_target_defaults(medea_view)
target_link_libraries(medea_view
  PUBLIC medea_analysis medea_replayer medea_genealogy medea_replay medea_engine fmt::fmt
  PRIVATE ZLIB::ZLIB)

# medea export: a log's events as tidy tables in SQLite (Debian's libsqlite3) and CSV, with the
# data dictionary they are described by (docs/columns.md).
find_package(SQLite3 REQUIRED)
add_library(medea_export STATIC
  export_columns.cpp
  export_csv.cpp
  export_log.cpp
  export_sqlite.cpp
)
medea_target_defaults(medea_export)
target_link_libraries(medea_export
  PUBLIC medea_genealogy medea_replayer medea_replay medea_engine fmt::fmt
  PRIVATE SQLite::SQLite3)
