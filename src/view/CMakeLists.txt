# The 3-D viewer page and the benchmark report (docs/viewer.md): self-contained HTML files. The pages'
# own text (viewer.*, report.*), Debian's three.js (libjs-three, r111) and Chart.js (libjs-chart.js)
# are compiled in as text, so that writing a page reads no file besides its input.
find_file(CRPLAN_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
  DOC "three.js (Debian's libjs-three), inlined into the viewer pages")
find_file(CRPLAN_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
  NO_DEFAULT_PATH DOC "three.js' OrbitControls (libjs-three's examples/js), inlined into the viewer pages")
if(NOT CRPLAN_THREE_JS OR NOT CRPLAN_ORBIT_CONTROLS_JS)
  message(FATAL_ERROR "three.js not found under /usr/share/javascript/three (scripts/install-deps.sh installs "
                      "libjs-three); set CRPLAN_THREE_JS and CRPLAN_ORBIT_CONTROLS_JS to its files")
endif()

find_file(CRPLAN_CHART_JS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH
  DOC "Chart.js (Debian's libjs-chart.js), inlined into the benchmark reports")
if(NOT CRPLAN_CHART_JS)
  message(FATAL_ERROR "Chart.js not found under /usr/share/javascript/chart.js (scripts/install-deps.sh installs "
                      "libjs-chart.js); set CRPLAN_CHART_JS to its chart.min.js")
endif()

set(embedded)
foreach(pair "viewerHtml;${CMAKE_CURRENT_SOURCE_DIR}/viewer.html" "viewerJs;${CMAKE_CURRENT_SOURCE_DIR}/viewer.js"
             "threeJs;${CRPLAN_THREE_JS}" "orbitControlsJs;${CRPLAN_ORBIT_CONTROLS_JS}"
             "reportHtml;${CMAKE_CURRENT_SOURCE_DIR}/report.html" "reportJs;${CMAKE_CURRENT_SOURCE_DIR}/report.js"
             "chartJs;${CRPLAN_CHART_JS}")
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

crplan_module(view PUBLIC crplan_scene crplan_render PRIVATE crplan_collision nlohmann_json::nlohmann_json)
target_sources(crplan_view PRIVATE ${embedded})
