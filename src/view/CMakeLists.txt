# The 3-D viewer page (docs/viewer.md): a scene and paths as one self-contained HTML file.
# The page's own text (viewer.html, viewer.js) and Debian's three.js (libjs-three, r111) are
# compiled in as text, so that writing a page reads no file besides the scene's.
find_file(CRPLAN_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
  DOC "three.js (Debian's libjs-three), inlined into the viewer pages")
find_file(CRPLAN_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
  NO_DEFAULT_PATH DOC "three.js' OrbitControls (libjs-three's examples/js), inlined into the viewer pages")
if(NOT CRPLAN_THREE_JS OR NOT CRPLAN_ORBIT_CONTROLS_JS)
  message(FATAL_ERROR "three.js not found under /usr/share/javascript/three (scripts/install-deps.sh installs "
                      "libjs-three); set CRPLAN_THREE_JS and CRPLAN_ORBIT_CONTROLS_JS to its files")
endif()

set(embedded)
foreach(pair "viewerHtml;${CMAKE_CURRENT_SOURCE_DIR}/viewer.html" "viewerJs;${CMAKE_CURRENT_SOURCE_DIR}/viewer.js"
             "threeJs;${CRPLAN_THREE_JS}" "orbitControlsJs;${CRPLAN_ORBIT_CONTROLS_JS}")
  list(GET pair 0 symbol)
  list(GET pair 1 input)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded/${symbol}.cpp)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DSYMBOL=${symbol}
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    DEPENDS ${input} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
    COMMENT "Embedding ${input}")
  list(APPEND embedded ${output})
endforeach()

crplan_module(view PUBLIC crplan_scene PRIVATE crplan_collision nlohmann_json::nlohmann_json)
target_sources(crplan_view PRIVATE ${embedded})
