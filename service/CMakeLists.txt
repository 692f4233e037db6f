# spectra_server: the gRPC render job service (JobManager, ResultStore, RenderService), and the
# rules the command line shares with it (sweeps, SHA-256, JSON records). It uses
# the core only through core/include/spectra; the core never sees gRPC or protobuf.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB SPECTRA_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server/*.cpp)
add_library(spectra_server STATIC ${SPECTRA_SERVER_SOURCES})
target_include_directories(spectra_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spectra_server PUBLIC spectra_core spectra_proto gRPC::grpc++
                                            gRPC::grpc++_reflection OpenSSL::Crypto TBB::tbb
                                            nlohmann_json::nlohmann_json)
target_compile_options(spectra_server PRIVATE -Wall -Wextra)

# The `spectra` command line. Everything but main.cpp is the spectra_cli library, so that the
# suites in tests/service can test the client's parts (contact sheet, manifest, scene assets)
# in-process. FreeType draws the contact sheet's labels.
find_package(Freetype REQUIRED)
file(GLOB SPECTRA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM SPECTRA_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(spectra_cli STATIC ${SPECTRA_CLI_SOURCES})
target_include_directories(spectra_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(spectra_cli PUBLIC spectra_core spectra_server PNG::PNG Freetype::Freetype
                                         nlohmann_json::nlohmann_json)
target_compile_options(spectra_cli PRIVATE -Wall -Wextra)

add_executable(spectra ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
target_link_libraries(spectra PRIVATE spectra_cli)
target_compile_options(spectra PRIVATE -Wall -Wextra)
