# libFuzzer targets (docs/reliability.md): each calls the reader the program
# uses on bytes. Built only with -DDTEC_FUZZ=ON and clang; `make fuzz` runs
# them (fuzz/run-fuzzers.sh).
add_custom_target(dtec-fuzzers)
foreach(target config slot gaze gaze_cache channel_trace checkpoint serve_message)
  add_executable(fuzz-${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}_fuzzer.cpp)
  target_link_libraries(fuzz-${target} PRIVATE dtec_cli)
  target_link_options(fuzz-${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz-${target} PRIVATE DTEC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz-${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(dtec-fuzzers fuzz-${target})
endforeach()
# The protocol's target decodes messages: it links the service too (and with
# it dtec_proto, protobuf and gRPC). Its seeds are written by a small program
# of its own (fuzz/serve_message_seeds.cpp), built beside it.
target_link_libraries(fuzz-serve_message PRIVATE dtec_serve)
add_executable(serve-message-seeds ${CMAKE_CURRENT_SOURCE_DIR}/serve_message_seeds.cpp)
target_link_libraries(serve-message-seeds PRIVATE dtec_serve)
target_compile_definitions(serve-message-seeds PRIVATE DTEC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(serve-message-seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
