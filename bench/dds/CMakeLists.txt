# DDS round-trip benchmark (two processes). Built by CI, run by hand: build-dds/bin/skate-bench-dds
find_package(benchmark REQUIRED)

# The host side of the round trip; the integration tests define it when they are built.
if(NOT TARGET skate-dds-peer)
  add_executable(skate-dds-peer ${PROJECT_SOURCE_DIR}/tests/integration/dds/dds_peer.cc)
  target_link_libraries(skate-dds-peer PRIVATE skate::transport)
  skate_set_warnings(skate-dds-peer)
endif()

add_executable(skate-bench-dds dds_round_trip_bench.cc)
target_link_libraries(skate-bench-dds PRIVATE skate::transport benchmark::benchmark)
add_dependencies(skate-bench-dds skate-dds-peer)
skate_set_warnings(skate-bench-dds)
