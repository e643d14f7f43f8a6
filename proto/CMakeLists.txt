# The case schema is plain protobuf (the engine uses it, without gRPC).
set(case_proto ${CMAKE_CURRENT_SOURCE_DIR}/seaprop/v1/case.proto)
set(case_out ${CMAKE_BINARY_DIR}/seaprop/v1/case.pb.cc ${CMAKE_BINARY_DIR}/seaprop/v1/case.pb.h)
add_custom_command(
  OUTPUT ${case_out}
  COMMAND ${Protobuf_PROTOC_EXECUTABLE} --cpp_out=${CMAKE_BINARY_DIR} -I ${CMAKE_CURRENT_SOURCE_DIR} ${case_proto}
  DEPENDS ${case_proto}
  COMMENT "protoc case.proto")
add_library(seaprop_case_proto STATIC ${case_out})
target_include_directories(seaprop_case_proto PUBLIC ${CMAKE_BINARY_DIR})
target_link_libraries(seaprop_case_proto PUBLIC protobuf::libprotobuf)
# Generated code is not ours to warn about.
target_compile_options(seaprop_case_proto PRIVATE -w)
set_target_properties(seaprop_case_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
