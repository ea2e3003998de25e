# cmake -DINPUT=<file> -DOUTPUT=<file.cpp> -DFUNCTION=<name> -DNAMESPACE=<ns> -P embed_text.cmake
# Writes a C++ source defining `std::string_view <ns>::<name>()` that returns INPUT's bytes. The
# bytes are written as \x escapes, so any content (quotes, backslashes, non-ASCII) survives.
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR size "${hex_length} / 2")
set(lines "")
set(position 0)
while(position LESS hex_length)
  string(SUBSTRING "${hex}" ${position} 64 chunk)  # 32 bytes per source line
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "\\\\x\\1" chunk "${chunk}")
  string(APPEND lines "    \"${chunk}\"\n")
  math(EXPR position "${position} + 64")
endwhile()
get_filename_component(name "${INPUT}" NAME)
file(WRITE "${OUTPUT}.tmp"
"// Generated from ${name} by runtime/xml/embed_text.cmake; do not edit.
#include <string_view>

namespace ${NAMESPACE} {

std::string_view ${FUNCTION}() {
  static constexpr char kText[] =
${lines}    \"\";
  return {kText, ${size}};
}

}  // namespace ${NAMESPACE}
")
# Only touch the output when it changed, so that an unchanged schema does not recompile.
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
