# The map viewer behind `urbanmvs view`: a read-only HTTP server (cpp-httplib) over one map folder,
# the index of what the folder holds, the level-of-detail tile endpoint, and the web page (web/,
# embedded into the library at build time; three.js is served from Debian's libjs-three). Built when
# cpp-httplib (libcpp-httplib-dev) is found; without it there is no `urbanmvs view` and the viewer
# test says so. A leaf used by the CLI only, and not installed: the web page travels inside the
# binary, cpp-httplib is a run-time dependency of `urbanmvs` alone.
option(URBANMVS_BUILD_VIEWER "Build `urbanmvs view` when cpp-httplib is found" ON)
if(NOT URBANMVS_BUILD_VIEWER)
  message(STATUS "UrbanMVS: viewer OFF (URBANMVS_BUILD_VIEWER=OFF): no `urbanmvs view`")
  return()
endif()
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(HTTPLIB QUIET IMPORTED_TARGET GLOBAL cpp-httplib)
endif()
if(NOT HTTPLIB_FOUND)
  message(STATUS "UrbanMVS: viewer OFF (needs libcpp-httplib-dev): no `urbanmvs view`")
  return()
endif()

set(URBANMVS_THREE_JS_DIR /usr/share/javascript/three CACHE PATH
  "three.js for the viewer (Debian libjs-three): build/three.module.js, examples/jsm/controls/OrbitControls.js")
if(NOT EXISTS ${URBANMVS_THREE_JS_DIR}/build/three.module.js)
  message(STATUS "UrbanMVS: viewer: no three.js in ${URBANMVS_THREE_JS_DIR} (libjs-three); "
    "`urbanmvs view` will refuse to start until it is there")
endif()

# The page's files as byte arrays in one generated source, rebuilt when a file changes.
set(web_files ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.js
  ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.css)
set(web_source ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc)
string(REPLACE ";" "|" web_file_list "${web_files}")
add_custom_command(OUTPUT ${web_source}
  COMMAND ${CMAKE_COMMAND} -DOUT=${web_source} -DFILES=${web_file_list}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${web_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding the viewer's web page" VERBATIM)

add_library(urbanmvs_viewer STATIC src/map_viewer.cc src/map_folder.cc src/path_guard.cc src/lod.cc
  src/png_encode.cc ${web_source})
add_library(urbanmvs::viewer ALIAS urbanmvs_viewer)
# eval's JSON helpers (src/json.h, in the eval library the viewer links anyway) write the index.
target_include_directories(urbanmvs_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/sdk/eval/src)
target_compile_definitions(urbanmvs_viewer PRIVATE URBANMVS_THREE_JS_DIR="${URBANMVS_THREE_JS_DIR}")
target_link_libraries(urbanmvs_viewer PUBLIC urbanmvs::core
  PRIVATE urbanmvs::map urbanmvs::io urbanmvs::eval PkgConfig::HTTPLIB PNG::PNG Threads::Threads)
urbanmvs_set_warnings(urbanmvs_viewer)
message(STATUS "UrbanMVS: viewer ON (cpp-httplib ${HTTPLIB_VERSION}, three.js from ${URBANMVS_THREE_JS_DIR})")
