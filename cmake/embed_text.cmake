# cmake -DINPUT=file -DOUTPUT=file.cpp -DNAMESPACE=ns -DSYMBOL=name -P embed_text.cmake
# Writes a C++ source defining `const char* const <NAMESPACE>::<SYMBOL>`: the file's text,
# byte for byte (after one leading newline, as the source it replaced had), in a raw
# string literal. boomerang_embed_text() runs it at build time.
file(READ "${INPUT}" text)
set(delimiter "boomerang_embed")
string(FIND "${text}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} holds the raw-string delimiter )${delimiter}\"")
endif()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by cmake/embed_text.cmake; edit that file, not this one.\n"
  "namespace ${NAMESPACE} {\n"
  "extern const char* const ${SYMBOL};\n"
  "const char* const ${SYMBOL} = R\"${delimiter}(\n${text})${delimiter}\";\n"
  "}  // namespace ${NAMESPACE}\n")
# Only touch the output when it changed, so an unchanged text rebuilds nothing.
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
