# integration tests (several processes)
add_subdirectory(dds)
