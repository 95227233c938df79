# cmake -DINPUT=<file.spv> -DOUTPUT=<file.h> -DVAR=<name> -P embed_spirv.cmake
# Wraps a SPIR-V binary produced at build time (spirv-opt output) into a C++ header of
# the same shape glslangValidator's --vn writes (`const uint32_t <name>[] = {...};`), so
# the optimised builds are included like every other corpus shader; no SPIR-V is committed.
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" length)
math(EXPR remainder "${length} % 8")
if(length EQUAL 0 OR NOT remainder EQUAL 0)
  message(FATAL_ERROR "${INPUT}: not a whole number of 32-bit words")
endif()
# Bytes are little-endian: "aabbccdd" becomes 0xddccbbaa.
string(REGEX REPLACE "(..)(..)(..)(..)" "0x\\4\\3\\2\\1u,\n" words "${hex}")
file(WRITE "${OUTPUT}" "// Generated from ${INPUT} by tests/shader/embed_spirv.cmake.\n#pragma once\n#include <cstdint>\nconst uint32_t ${VAR}[] = {\n${words}};\n")
