# DDS types and the transport that maps them to skate::core types.
#
# skate::idl        C++ generated from *.idl by fastddsgen at build time (never committed);
#                   static, PIC so it can go into shared libraries.
# skate::transport  participants, typed writers/readers, lockstep over the profiles in
#                   configs/dds. Only processes (skate-host, skate-sim, skate-hal, tools) link
#                   it; skate::core and the plugins never do.

find_program(FASTDDSGEN fastddsgen REQUIRED)
find_package(Threads REQUIRED)
# Only to check DDS-Security files before Fast DDS (which links it too) silently rejects them.
find_package(OpenSSL REQUIRED)

set(SKATE_IDL_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/skate_msgs.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/twist.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/ros2_msgs.idl)

set(SKATE_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(SKATE_IDL_SOURCES)
set(SKATE_IDL_HEADERS)
foreach(idl ${SKATE_IDL_FILES})
  get_filename_component(stem ${idl} NAME_WE)
  list(APPEND SKATE_IDL_SOURCES ${SKATE_IDL_OUT}/${stem}.cxx ${SKATE_IDL_OUT}/${stem}PubSubTypes.cxx)
  list(APPEND SKATE_IDL_HEADERS ${SKATE_IDL_OUT}/${stem}.h ${SKATE_IDL_OUT}/${stem}PubSubTypes.h)
endforeach()

# One fastddsgen run for all files: each run starts a JVM (~1.5 s). fastddsgen needs the output
# directory to exist.
add_custom_command(
  OUTPUT ${SKATE_IDL_SOURCES} ${SKATE_IDL_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${SKATE_IDL_OUT}
  COMMAND ${FASTDDSGEN} -replace -d ${SKATE_IDL_OUT} ${SKATE_IDL_FILES}
  DEPENDS ${SKATE_IDL_FILES}
  COMMENT "fastddsgen: generating DDS types from idl/*.idl"
  VERBATIM)

add_library(skate_idl STATIC ${SKATE_IDL_SOURCES})
add_library(skate::idl ALIAS skate_idl)
set_target_properties(skate_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(skate_idl PUBLIC $<BUILD_INTERFACE:${SKATE_IDL_OUT}>)
target_link_libraries(skate_idl PUBLIC fastrtps fastcdr)
# Generated code: not ours to fix, so no project warnings on it.
target_compile_options(skate_idl PRIVATE -w)

add_library(skate_transport STATIC
  transport/src/dds_environment.cc
  transport/src/endpoint.cc
  transport/src/lockstep.cc
  transport/src/mapping.cc
  transport/src/messages.cc
  transport/src/participant.cc
  transport/src/security.cc)
add_library(skate::transport ALIAS skate_transport)
set_target_properties(skate_transport PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(skate_transport PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/transport/include>)
# skate::idl is public: mapping.h exposes the generated types to tests and raw-DDS tools.
target_link_libraries(skate_transport PUBLIC skate::core skate::idl PRIVATE Threads::Threads OpenSSL::Crypto)
# Last place the profiles are looked for: the source tree, for executables run from the build
# tree (installed ones find <prefix>/share/skate/configs/dds first).
target_compile_definitions(skate_transport PRIVATE
  SKATE_DDS_SOURCE_PROFILES_DIR="${PROJECT_SOURCE_DIR}/configs/dds")
skate_set_warnings(skate_transport)
