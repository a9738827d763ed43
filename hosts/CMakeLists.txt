add_subdirectory(mimic)
