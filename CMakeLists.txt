cmake_minimum_required(VERSION 3.22)
project(Skate VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Force-controlled quadrupeds on skates: plugins, DDS, Bullet")

# ---- options -------------------------------------------------------------------------------
option(SKATE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(SKATE_BUILD_TESTS "Build the tests" ON)
option(SKATE_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
option(SKATE_BUILD_TOOLS "Build the skate command-line front end" ON)
option(SKATE_USE_CCACHE "Use ccache when it is found" ON)
option(SKATE_SANITIZE "Build with AddressSanitizer and UBSan (cmake/SkateSanitize.cmake)" OFF)
option(SKATE_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, with SKATE_SANITIZE)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# -O3 rather than RelWithDebInfo's -O2: the control tick is the product (bench/control, one
# tick 12.6 -> 11.0 us p50 on a 2-core machine from this alone; the logs are byte-identical,
# as x86-64 without -march has no FMA to contract into). Not in the sanitizer tree, whose
# speed is not measured.
if(NOT SKATE_SANITIZE)
  string(REPLACE "-O2" "-O3" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
  # The libraries' own calls need not go through the PLT (they are not interposed): GCC may
  # then inline across them, as clang does by default. 2-3 % of a tick; numerics unchanged.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

if(SKATE_USE_CCACHE)
  find_program(SKATE_CCACHE ccache)
  if(SKATE_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${SKATE_CCACHE})
  endif()
endif()

include(GNUInstallDirs)
# The build tree mirrors the install prefix (bin/, lib/, lib/skate/plugins/) so that the
# executables find their plugins relative to themselves in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(SKATE_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/skate/plugins)
set(SKATE_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/${SKATE_PLUGIN_INSTALL_DIR})
set(SKATE_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/skate)
# Installed binaries find lib/ relative to themselves: the prefix is relocatable.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(SkateWarnings)
include(SkatePlugin)
include(SkateSanitize)

# ---- dependencies (all Debian packages; scripts/install-deps.sh installs them) -------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's bullet.pc is single precision; find_package(Bullet CONFIG) returns relative paths
# (bullet3 #4624), so pkg-config it is.
pkg_check_modules(BT REQUIRED IMPORTED_TARGET bullet)
set(SKATE_BULLET_VERSION ${BT_VERSION})
find_package(octomap REQUIRED)

# ---- parts ---------------------------------------------------------------------------------
# Dependencies point down only: core (SDK) <- evaluation, idl (transport) <- runtime <- apps.
add_subdirectory(core)
add_subdirectory(evaluation)
add_subdirectory(idl)
add_subdirectory(plugins)
add_subdirectory(sim)
add_subdirectory(runtime)
add_subdirectory(hal)
add_subdirectory(apps)
if(SKATE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(SKATE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SKATE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

install(DIRECTORY configs/ DESTINATION ${SKATE_DATA_INSTALL_DIR}/configs)

# ---- package export for find_package(Skate) -------------------------------------------------
include(CMakePackageConfigHelpers)
set(SKATE_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Skate)
install(EXPORT SkateTargets NAMESPACE skate:: DESTINATION ${SKATE_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/SkateConfig.cmake.in
  ${PROJECT_BINARY_DIR}/SkateConfig.cmake
  INSTALL_DESTINATION ${SKATE_CMAKE_INSTALL_DIR}
  PATH_VARS SKATE_PLUGIN_INSTALL_DIR SKATE_DATA_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/SkateConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/SkateConfig.cmake
              ${PROJECT_BINARY_DIR}/SkateConfigVersion.cmake
              cmake/SkatePlugin.cmake
        DESTINATION ${SKATE_CMAKE_INSTALL_DIR})
