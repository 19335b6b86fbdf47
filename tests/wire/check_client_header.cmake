# client.hpp must name no generated IDL type (and pull in no Fast DDS header): preprocesses a file that includes
# only it, with every include folder the client library's users get, and fails if contimo_msgs or fastdds appears.
#   cmake -DCXX=... -DINCLUDES="a|b|..." -DSOURCE=... -P check_client_header.cmake
set(flags -std=c++17 -E)
string(REPLACE "|" ";" includes "${INCLUDES}")  # "|": a ";" would split the argument in add_test
foreach(dir IN LISTS includes)
  list(APPEND flags -I${dir})
endforeach()
execute_process(COMMAND ${CXX} ${flags} ${SOURCE} OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cannot preprocess ${SOURCE}: ${err}")
endif()
foreach(word contimo_msgs fastdds fastcdr)
  string(FIND "${out}" "${word}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "contimo_client/client.hpp brings in '${word}' (IDL and DDS types belong in raw.hpp)")
  endif()
endforeach()
message(STATUS "client.hpp names no IDL or DDS type")
