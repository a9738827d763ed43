# cmake -DINPUT=file -DOUTPUT=file.cpp [-DNAME=symbol] -P MimicEmbed.cmake
# Writes `extern const char* const <NAME>` (default mimic_default_pipeline) holding the file's
# text, so a binary carries a shipped file (the default pipeline, a robot's URDF) in itself.
if(NOT NAME)
  set(NAME mimic_default_pipeline)
endif()
file(READ ${INPUT} text)
file(WRITE ${OUTPUT} "// Generated from ${INPUT}; do not edit.\n"
  "extern const char* const ${NAME};\n"
  "const char* const ${NAME} = R\"mimic_embed(${text})mimic_embed\";\n")
