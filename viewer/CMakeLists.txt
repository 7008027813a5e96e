# The replay page of `medea view`: the ES modules, page.html and style.css bundled into one
# self-contained HTML file (bundle.cmake, no node needed), which the medea binary embeds.
# (bundle.cmake lists the modules in their order; tests/bundle.test.js checks it has them all.)
file(GLOB MEDEA_VIEWER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.js")
list(APPEND MEDEA_VIEWER_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/page.html" "${CMAKE_CURRENT_SOURCE_DIR}/style.css")

set(MEDEA_VIEWER_BUNDLE "${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.html")
add_custom_command(
  OUTPUT "${MEDEA_VIEWER_BUNDLE}"
  COMMAND "${CMAKE_COMMAND}" "-DIN=${CMAKE_CURRENT_SOURCE_DIR}" "-DOUT=${MEDEA_VIEWER_BUNDLE}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/bundle.cmake"
  DEPENDS ${MEDEA_VIEWER_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/bundle.cmake"
  COMMENT "Bundling the replay page (viewer_bundle.html)"
  VERBATIM)
add_custom_target(medea_viewer_bundle DEPENDS "${MEDEA_VIEWER_BUNDLE}")
set(MEDEA_VIEWER_BUNDLE "${MEDEA_VIEWER_BUNDLE}" PARENT_SCOPE)

# The page's unit tests, where node is installed (node --test, no packages needed).
find_program(MEDEA_NODE node)
if(MEDEA_NODE)
  add_test(NAME viewer_js_tests
           COMMAND "${MEDEA_NODE}" --test "${CMAKE_CURRENT_SOURCE_DIR}/tests/"
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
endif()
