# An out-of-tree Skate plugin project: an inline skate (two passive wheels in a row and a push
# claw). It knows Skate only through the installed SDK:
#
#   cmake -S examples/inline_skate -B build-inline -DCMAKE_PREFIX_PATH=/opt/skate
#   cmake --build build-inline
#   SKATE_PLUGIN_PATH=$PWD/build-inline /opt/skate/bin/skate run build-inline/configs/inline_straight.xml
cmake_minimum_required(VERSION 3.22)
project(skate_inline_skate VERSION 0.1.0 LANGUAGES CXX)

find_package(Skate 0.1 REQUIRED)

# The plugin library: libinline_skate.so, loaded by the class name in the XML config.
skate_add_plugin(inline_skate src/inline_skate.cc)
target_compile_options(inline_skate PRIVATE -Wall -Wextra -Wpedantic)

# The configs run from the build tree, next to what they need from the installed SDK: the robot
# description (URDF) and the flat world. Copying them keeps the configs' relative paths valid
# wherever the SDK is installed (SKATE_DATA_DIR comes from SkateConfig.cmake).
set(config_dir ${CMAKE_CURRENT_BINARY_DIR}/configs)
foreach(file anymal_b_inline.xml inline_straight.xml)
  configure_file(configs/${file} ${config_dir}/${file} COPYONLY)
endforeach()
configure_file(${SKATE_DATA_DIR}/configs/robots/anymal_b.urdf ${config_dir}/anymal_b.urdf COPYONLY)
configure_file(${SKATE_DATA_DIR}/configs/worlds/flat.xml ${config_dir}/flat.xml COPYONLY)

# `cmake --install` puts the plugin where an installed Skate finds it without SKATE_PLUGIN_PATH
# when the prefix is the SDK's own (SKATE_PLUGIN_DIR), else into <prefix>/lib/skate/plugins.
include(GNUInstallDirs)
install(TARGETS inline_skate LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/skate/plugins)
