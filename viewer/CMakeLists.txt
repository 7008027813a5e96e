# The replay page: ES modules, a stylesheet and an HTML template, bundled into one HTML file
# (bundle.cmake, which lists the modules in dependency order; no node needed) that replay/
# compiles into the medea binary.
file(GLOB MEDEA_VIEWER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.js ${CMAKE_CURRENT_SOURCE_DIR}/*.css
  ${CMAKE_CURRENT_SOURCE_DIR}/*.html)
set(MEDEA_VIEWER_BUNDLE ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.html)
set(MEDEA_VIEWER_BUNDLE ${MEDEA_VIEWER_BUNDLE} PARENT_SCOPE)
add_custom_command(
  OUTPUT ${MEDEA_VIEWER_BUNDLE}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${MEDEA_VIEWER_BUNDLE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bundle.cmake
  DEPENDS ${MEDEA_VIEWER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/bundle.cmake
  COMMENT "Bundling the replay page")
add_custom_target(medea_viewer_bundle DEPENDS ${MEDEA_VIEWER_BUNDLE})
