# inpipe_view: `inpipe view RUN_DIR` writes one self-contained HTML page replaying a run.
# The page's 3-D uses three.js from the npm registry, fetched at build time with `npm ci` from the
# committed web/package.json + web/package-lock.json and inlined into the generated C++.
find_program(INPIPE_NPM npm)
find_program(INPIPE_NODE NAMES node nodejs)
if(NOT INPIPE_NPM OR NOT INPIPE_NODE)
  message(FATAL_ERROR
    "inpipe's viewer (src/view) needs npm and Node.js at build time to fetch three.js from the npm "
    "registry (src/view/web/package-lock.json). Install npm (Debian package 'npm', or Node.js with npm); "
    "or configure with -DINPIPE_WITH_VIEW=OFF to build without the viewer (inpipe view and run --view).")
endif()

set(web_src ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(web_bin ${CMAKE_CURRENT_BINARY_DIR}/web)
set(three_js ${web_bin}/node_modules/three/build/three.min.js)
file(MAKE_DIRECTORY ${web_bin})
add_custom_command(
  OUTPUT ${three_js}
  COMMAND ${CMAKE_COMMAND} -E copy ${web_src}/package.json ${web_src}/package-lock.json ${web_bin}/
  COMMAND ${INPIPE_NPM} ci --no-audit --no-fund --ignore-scripts --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${three_js}
  WORKING_DIRECTORY ${web_bin}
  DEPENDS ${web_src}/package.json ${web_src}/package-lock.json
  COMMENT "npm ci: fetching three.js for inpipe view (needs npm and the npm registry)"
  VERBATIM)

set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_web.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${INPIPE_NODE} ${web_src}/embed.js ${embedded} ${three_js} ${web_src}/viewer.html
  DEPENDS ${web_src}/embed.js ${web_src}/viewer.html ${three_js}
  COMMENT "Embedding three.js and the viewer page"
  VERBATIM)

add_library(inpipe_view STATIC view.cpp ${embedded})
inpipe_module(view)
target_link_libraries(inpipe_view PUBLIC inpipe::sim inpipe::config inpipe::network inpipe::obstacles inpipe::core PRIVATE nlohmann_json::nlohmann_json)
