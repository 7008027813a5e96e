# The event vocabulary and the log format (Cap'n Proto in zstd frames).

# The vocabulary (event.h, event_sink.h) is below the engine, which emits it: it depends on
# src/common only (ids, time), never on src/engine.
add_library(medea_event_vocabulary STATIC
  event.cpp
)
medea_target_defaults(medea_event_vocabulary)
target_link_libraries(medea_event_vocabulary PUBLIC medea_common)

# The log schema, compiled by capnp into the build tree. The generated code is not ours: it gets
# no -Wall -Wextra, and its include directory is SYSTEM so its inline code does not warn in ours.
# Sources are named relative to the project root, so the header is "events/medea_log.capnp.h".
set(MEDEA_CAPNP_OUT "${PROJECT_BINARY_DIR}/generated")
file(MAKE_DIRECTORY "${MEDEA_CAPNP_OUT}/events")
set(CAPNPC_OUTPUT_DIR "${MEDEA_CAPNP_OUT}")
set(CAPNPC_SRC_PREFIX "${PROJECT_SOURCE_DIR}")
capnp_generate_cpp(MEDEA_LOG_CAPNP_SRCS MEDEA_LOG_CAPNP_HDRS medea_log.capnp)
add_library(medea_log_schema STATIC ${MEDEA_LOG_CAPNP_SRCS})
target_include_directories(medea_log_schema SYSTEM PUBLIC "${MEDEA_CAPNP_OUT}")
target_link_libraries(medea_log_schema PUBLIC CapnProto::capnp)

# The log: writer and reader (see docs/log_format.md; constants in log_format.h).
add_library(medea_log STATIC
  byte_io.cpp
  crc32c.cpp
  event_codec.cpp
  frame_reading.cpp
  log_writer.cpp
  log_hash.cpp
  log_reader.cpp
)
medea_target_defaults(medea_log)
target_link_libraries(medea_log
  PUBLIC medea_event_vocabulary
  PRIVATE medea_log_schema zstd::libzstd_shared fmt::fmt)
