
add_subdirectory(dds)
