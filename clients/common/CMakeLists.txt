# What `contimo --json` prints, shared by every program that answers in that JSON: the CLI (clients/contimo) and
# the HTTP gateway (clients/gateway), so the two can never drift apart.
add_library(contimo_json_output STATIC src/json_output.cpp)
target_include_directories(contimo_json_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(contimo_json_output PUBLIC contimo::solver contimo::trajectory contimo::workspace nlohmann_json::nlohmann_json)
contimo_target_options(contimo_json_output)
add_library(contimo::json_output ALIAS contimo_json_output)

if(CONTIMO_BUILD_SERVICE)
  # `contimo status --json`: the daemon's status sample as JSON (needs the client library's ServiceStatus).
  add_library(contimo_status_json STATIC src/status_json.cpp)
  target_include_directories(contimo_status_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(contimo_status_json PUBLIC contimo::client nlohmann_json::nlohmann_json)
  contimo_target_options(contimo_status_json)
  add_library(contimo::status_json ALIAS contimo_status_json)
endif()

# Reading an input file or "-" (standard input): contimo plan --spec, contimo-pick-and-place --jobs. Header only.
add_library(contimo_text_input INTERFACE)
target_include_directories(contimo_text_input INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(contimo::text_input ALIAS contimo_text_input)
