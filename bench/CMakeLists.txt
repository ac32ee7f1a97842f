add_subdirectory(sim)
add_subdirectory(dds)
add_subdirectory(control)
