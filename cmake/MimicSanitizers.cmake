# ASan + UBSan for the whole build (MIMIC_SANITIZE=ON); CI runs the suite twice, with and without.
if(MIMIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
