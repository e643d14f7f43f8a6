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

# The service API (gRPC): only with the service.
if(SEAPROP_BUILD_SERVICE)
  find_package(gRPC CONFIG REQUIRED)
  find_program(SEAPROP_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
  set(api_protos runs case_service run_service worker_service)
  set(api_srcs)
  set(api_deps ${case_proto})
  foreach(p ${api_protos})
    list(APPEND api_deps ${CMAKE_CURRENT_SOURCE_DIR}/seaprop/v1/${p}.proto)
  endforeach()
  foreach(p ${api_protos})
    set(src ${CMAKE_CURRENT_SOURCE_DIR}/seaprop/v1/${p}.proto)
    set(out
      ${CMAKE_BINARY_DIR}/seaprop/v1/${p}.pb.cc ${CMAKE_BINARY_DIR}/seaprop/v1/${p}.pb.h
      ${CMAKE_BINARY_DIR}/seaprop/v1/${p}.grpc.pb.cc ${CMAKE_BINARY_DIR}/seaprop/v1/${p}.grpc.pb.h)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${Protobuf_PROTOC_EXECUTABLE} --cpp_out=${CMAKE_BINARY_DIR}
              --grpc_out=${CMAKE_BINARY_DIR} --plugin=protoc-gen-grpc=${SEAPROP_GRPC_CPP_PLUGIN}
              -I ${CMAKE_CURRENT_SOURCE_DIR} ${src}
      DEPENDS ${api_deps}
      COMMENT "protoc ${p}.proto (gRPC)")
    list(APPEND api_srcs ${out})
  endforeach()
  add_library(seaprop_api_proto STATIC ${api_srcs})
  target_include_directories(seaprop_api_proto PUBLIC ${CMAKE_BINARY_DIR})
  target_link_libraries(seaprop_api_proto PUBLIC seaprop_case_proto gRPC::grpc++ protobuf::libprotobuf)
  target_compile_options(seaprop_api_proto PRIVATE -w)
  set_target_properties(seaprop_api_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
