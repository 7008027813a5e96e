# Writes a C++ source defining a function that returns a text file's bytes, so that the text is
# compiled into the binary (a raw string literal could be cut by a compiler's length limits).
#   cmake -DINPUT=page.html -DOUTPUT=page.cpp -DFUNCTION=medea::ViewerPageTemplate
#         -DHEADER=replay/view_page.h -P embed_text.cmake
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR byte_count "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
# Break the initialiser into lines of 16 bytes.
string(REGEX REPLACE "(('[^']*',){16})" "\\1\n" bytes "${bytes}")
string(REGEX MATCH "^(.*)::([^:]+)$" _ "${FUNCTION}")
set(namespace "${CMAKE_MATCH_1}")
set(name "${CMAKE_MATCH_2}")
file(WRITE "${OUTPUT}.tmp"
"// Generated from ${INPUT} by cmake/embed_text.cmake: do not edit.\n"
"#include \"${HEADER}\"\n\n"
"namespace ${namespace} {\n"
"namespace {\n"
"constexpr char kBytes[] = {\n${bytes}'\\0'};\n"
"}  // namespace\n\n"
"std::string_view ${name}() { return {kBytes, ${byte_count}}; }\n\n"
"}  // namespace ${namespace}\n")
# Only touch the output when it changes, so that an unchanged page does not relink the world.
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
