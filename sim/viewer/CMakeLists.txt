# The replay viewer's page (docs/viewer.md): `npm ci` installs the pinned packages of package-lock.json
# into build/viewer, esbuild bundles web/ into build/viewer/viewer.js and viewer.css, beside index.html.
# The page then needs no network. Built with the rest when Node.js and npm are on the machine.
find_program(STRIDE_NODE node)
find_program(STRIDE_NPM npm)
if(NOT STRIDE_NODE OR NOT STRIDE_NPM)
  message(STATUS "Stride viewer: not built (node and npm are needed; ./stride build installs them)")
  return()
endif()

set(viewer_dir ${PROJECT_BINARY_DIR}/viewer)
set(installed ${viewer_dir}/node_modules/.package-lock.json)
file(MAKE_DIRECTORY ${viewer_dir})  # the working directory of npm ci
add_custom_command(OUTPUT ${installed}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${viewer_dir}
  COMMAND ${STRIDE_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${viewer_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "Installing the viewer's npm packages (package-lock.json)")

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
# NODE_PATH: the sources import the packages installed in the build folder, not beside them.
add_custom_command(OUTPUT ${viewer_dir}/viewer.js ${viewer_dir}/viewer.css ${viewer_dir}/index.html
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${viewer_dir}/node_modules
          ${viewer_dir}/node_modules/.bin/esbuild ${CMAKE_CURRENT_SOURCE_DIR}/web/main.js --bundle --format=esm
          --minify --log-level=warning --outfile=${viewer_dir}/viewer.js
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html ${viewer_dir}
  DEPENDS ${sources} ${installed}
  COMMENT "Bundling the viewer (esbuild)")
add_custom_target(stride_viewer ALL DEPENDS ${viewer_dir}/viewer.js)
