# Build-time host tools.
#
# rgb2spec_opt fits the Jakob & Hanika 2019 RGB-to-spectrum coefficient table for linear sRGB
# (see tools/rgb2spec_opt.cpp). A custom command runs it at build time and the table is embedded
# into spectra_core with the assembler's .incbin (rgb2spec_table.S.in), read by
# core/src/color/rgb_to_spectrum.cpp. SPECTRA_RGB2SPEC_TABLE names a pre-generated table to embed instead.
#
# This directory is added after core/ (it attaches the table to spectra_core, which needs
# CMake >= 3.13 for target_link_libraries across directories).

set(SPECTRA_RGB2SPEC_TABLE "" CACHE FILEPATH
    "Pre-generated RGB-to-spectrum table (rgb2spec_opt output) to embed instead of fitting one")

add_executable(rgb2spec_opt rgb2spec_opt.cpp)
target_link_libraries(rgb2spec_opt PRIVATE Threads::Threads)
# The fit needs optimisation even in Debug builds to finish in seconds; -fno-math-errno lets the
# integration loop vectorise (sqrt no longer writes errno).
target_compile_options(rgb2spec_opt PRIVATE -Wall -Wextra -O3 -fno-math-errno)
# SPECTRA_SANITIZE adds -fsanitize=... to every target of the project. This host tool only
# produces data, which the sanitized test suite then checks, and under ASan+UBSan the fit takes
# minutes, so it is built without them.
foreach(_prop COMPILE_OPTIONS LINK_OPTIONS)
  get_target_property(_opts rgb2spec_opt ${_prop})
  if(_opts)
    list(FILTER _opts EXCLUDE REGEX "^-f(no-)?sanitize")
    set_target_properties(rgb2spec_opt PROPERTIES ${_prop} "${_opts}")
  endif()
endforeach()

set(_cmf_csv ${CMAKE_SOURCE_DIR}/core/data/cie1931_2deg_xyz_1nm.csv)
set(_d65_csv ${CMAKE_SOURCE_DIR}/core/data/cie_d65_5nm.csv)
if(SPECTRA_RGB2SPEC_TABLE)
  get_filename_component(_table "${SPECTRA_RGB2SPEC_TABLE}" ABSOLUTE BASE_DIR "${CMAKE_SOURCE_DIR}")
  if(NOT EXISTS "${_table}" OR IS_DIRECTORY "${_table}")
    message(FATAL_ERROR "SPECTRA_RGB2SPEC_TABLE: '${SPECTRA_RGB2SPEC_TABLE}' is not a file "
                        "(expected a table written by rgb2spec_opt)")
  endif()
  message(STATUS "Embedding the pre-generated RGB-to-spectrum table ${_table}")
  # Still buildable on demand (cmake --build . --target rgb2spec_opt) to regenerate a table.
  set_target_properties(rgb2spec_opt PROPERTIES EXCLUDE_FROM_ALL ON)
else()
  set(_table ${CMAKE_CURRENT_BINARY_DIR}/rgb2spec_srgb.bin)
  add_custom_command(
    OUTPUT ${_table}
    COMMAND rgb2spec_opt ${_cmf_csv} ${_d65_csv} ${_table} --res 64
    DEPENDS rgb2spec_opt ${_cmf_csv} ${_d65_csv}
    COMMENT "Fitting the RGB-to-spectrum coefficient table (rgb2spec_opt, 3 x 64^3 cells)"
    VERBATIM)
endif()

# The .S file names the table by absolute path; OBJECT_DEPENDS re-assembles it when the table
# changes (the preprocessor's dependency scan does not see .incbin).
set(SPECTRA_RGB2SPEC_TABLE_FILE ${_table})
set(_asm ${CMAKE_CURRENT_BINARY_DIR}/rgb2spec_table.S)
configure_file(rgb2spec_table.S.in ${_asm} @ONLY)
set_source_files_properties(${_asm} PROPERTIES OBJECT_DEPENDS ${_table})
add_library(spectra_rgb2spec_table OBJECT ${_asm} ${_table})
target_link_libraries(spectra_core PRIVATE spectra_rgb2spec_table)
