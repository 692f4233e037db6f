# One .cpp per public header; new concepts are picked up without editing this file.
file(GLOB_RECURSE SPECTRA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

add_library(spectra_core STATIC ${SPECTRA_CORE_SOURCES})
target_include_directories(spectra_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(spectra_core
  PUBLIC TBB::tbb Threads::Threads
  PRIVATE embree OpenEXR::OpenEXR pugixml::pugixml tinyobjloader::tinyobjloader ZLIB::ZLIB PNG::PNG JPEG::JPEG)
# stb_image (libstb-dev) is used from its header: textures/stb_image_file.cpp compiles its
# implementation, so the sanitizer and fuzzing builds instrument it like our own code.
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
target_include_directories(spectra_core PRIVATE ${STB_INCLUDE_DIR})
target_compile_options(spectra_core PRIVATE -Wall -Wextra)
target_compile_definitions(spectra_core PRIVATE SPECTRA_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Tabulated data (CIE, conductors, ...) compiled into the library: see data/CMakeLists.txt.
include(${CMAKE_CURRENT_SOURCE_DIR}/data/embed_data.cmake)
