# skate view (docs/view.md): the replay page's assets, bundled from web/ by esbuild into
# <build>/share/skate/web (never committed), and the library that writes a run's replay folder.

set(SKATE_WEB_DIR ${PROJECT_SOURCE_DIR}/web)
set(SKATE_WEB_OUT ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/skate/web)
set(SKATE_ESBUILD ${SKATE_WEB_DIR}/node_modules/.bin/esbuild)
if(NOT EXISTS ${SKATE_ESBUILD})
  message(WARNING "web/node_modules is missing (scripts/install-deps.sh runs npm ci): the "
                  "replay page is not bundled and skate view will say so")
else()
  file(GLOB SKATE_WEB_SOURCES CONFIGURE_DEPENDS ${SKATE_WEB_DIR}/src/*.js)
  # One classic script (IIFE): Chromium runs neither ES modules nor fetch() from file://.
  add_custom_command(
    OUTPUT ${SKATE_WEB_OUT}/app.js ${SKATE_WEB_OUT}/app.css ${SKATE_WEB_OUT}/index.html
    COMMAND ${SKATE_ESBUILD} ${SKATE_WEB_DIR}/src/app.js --bundle --format=iife --minify
            --target=es2020 --log-level=warning --outfile=${SKATE_WEB_OUT}/app.js
    COMMAND ${CMAKE_COMMAND} -E copy ${SKATE_WEB_DIR}/src/index.html ${SKATE_WEB_OUT}/index.html
    DEPENDS ${SKATE_WEB_SOURCES} ${SKATE_WEB_DIR}/src/index.html ${SKATE_WEB_DIR}/package-lock.json
    WORKING_DIRECTORY ${SKATE_WEB_DIR}
    COMMENT "Bundling the replay page (esbuild)")
  add_custom_target(skate_web_bundle ALL
    DEPENDS ${SKATE_WEB_OUT}/app.js ${SKATE_WEB_OUT}/app.css ${SKATE_WEB_OUT}/index.html)
  install(FILES ${SKATE_WEB_OUT}/app.js ${SKATE_WEB_OUT}/app.css ${SKATE_WEB_OUT}/index.html
          DESTINATION ${CMAKE_INSTALL_DATADIR}/skate/web)
endif()

# cpp-httplib 0.11 (Debian's libcpp-httplib-dev builds it as a library, cpp-httplib.pc):
# skate view --serve and --live (Server-Sent Events).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(skate_view STATIC float_encoding.cc replay_scene.cc replay_frames.cc
            replay_writer.cc replay_server.cc run_index.cc live_view.cc mesh_file.cc)
target_link_libraries(skate_view PUBLIC skate::evaluation skate::sim_physics
                      PRIVATE skate::transport skate::runtime urdfdom::urdfdom_model tinyxml2::tinyxml2
                              PkgConfig::HTTPLIB)
skate_set_warnings(skate_view)
if(TARGET skate_web_bundle)
  add_dependencies(skate_view skate_web_bundle)
endif()
