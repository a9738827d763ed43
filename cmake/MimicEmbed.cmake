# cmake -DINPUT=file.toml -DOUTPUT=file.cpp -P MimicEmbed.cmake
# Writes `extern const char* const mimic_default_pipeline` holding the file's text.
file(READ ${INPUT} text)
file(WRITE ${OUTPUT} "// Generated from ${INPUT}; do not edit.\n"
  "extern const char* const mimic_default_pipeline;\n"
  "const char* const mimic_default_pipeline = R\"mimic_embed(${text})mimic_embed\";\n")
