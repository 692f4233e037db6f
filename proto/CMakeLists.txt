# spectra_proto: the C++ messages and gRPC stubs generated with protoc and grpc_cpp_plugin from
# spectra/v1/render.proto and from gRPC's standard health protocol, grpc/health/v1/health.proto.
# Consumers include "spectra/v1/render.grpc.pb.h" and "grpc/health/v1/health.grpc.pb.h".
#
# Debian's libgrpc++-dev ships the server's health service but neither health.proto nor its
# client stub; the file comes from Debian's golang-google-grpc-dev (scripts/setup installs it).
find_path(SPECTRA_GRPC_HEALTH_PROTO_DIR grpc/health/v1/health.proto
  PATHS /usr/share/gocode/src/google.golang.org/grpc/debian/missing-sources/grpc/grpc-proto/master
  DOC "folder holding grpc/health/v1/health.proto (Debian: golang-google-grpc-dev)")
if(NOT SPECTRA_GRPC_HEALTH_PROTO_DIR)
  message(FATAL_ERROR "grpc/health/v1/health.proto not found: install golang-google-grpc-dev "
                      "(scripts/setup) or set SPECTRA_GRPC_HEALTH_PROTO_DIR")
endif()
set(_out ${CMAKE_CURRENT_BINARY_DIR}/gen)
if(TARGET gRPC::grpc_cpp_plugin)
  set(_grpc_plugin $<TARGET_FILE:gRPC::grpc_cpp_plugin>)
else()
  find_program(_grpc_plugin grpc_cpp_plugin REQUIRED)
endif()

# protoc_cpp(<include dir> <file relative to it>): adds the four generated files to _gen.
set(_gen)
function(protoc_cpp include_dir file)
  string(REGEX REPLACE "\\.proto$" "" _stem ${file})
  set(_files ${_out}/${_stem}.pb.cc ${_out}/${_stem}.pb.h ${_out}/${_stem}.grpc.pb.cc ${_out}/${_stem}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${_files}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_out}
    COMMAND protobuf::protoc -I ${include_dir} --cpp_out=${_out} --grpc_out=${_out}
            --plugin=protoc-gen-grpc=${_grpc_plugin} ${include_dir}/${file}
    DEPENDS ${include_dir}/${file}
    COMMENT "protoc ${file}"
    VERBATIM)
  set(_gen ${_gen} ${_files} PARENT_SCOPE)
endfunction()
protoc_cpp(${CMAKE_CURRENT_SOURCE_DIR} spectra/v1/render.proto)
protoc_cpp(${SPECTRA_GRPC_HEALTH_PROTO_DIR} grpc/health/v1/health.proto)

add_library(spectra_proto STATIC ${_gen})
target_include_directories(spectra_proto SYSTEM PUBLIC ${_out})
target_link_libraries(spectra_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
