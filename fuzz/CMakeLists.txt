# libFuzzer targets (SPECTRA_FUZZ=ON, clang only): one file per target, `<name>_fuzzer.cpp`,
# each with its seed corpus in corpus/<name>/ (written by make_seeds.py) and, where one helps, a
# dictionary in dict/ (fuzz/run passes it).
# The project around them is built with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt); only these executables link libFuzzer's main().
#
# Run them with bench/fuzz (long, with figures) or scripts/test (15 s each); `ctest -L fuzz`
# replays every seed corpus once.

# Inputs as files for the loaders (which all read from a path), the scene bundle format, and the
# contract checks of what the mesh and image readers return.
add_library(spectra_fuzz_support STATIC
  fuzz_folder.cpp scene_bundle.cpp mesh_checks.cpp bitmap_checks.cpp)
# tests/ for temp_folder.h: the folder each fuzzer writes its inputs into.
# core's public headers only (plain structs and constants), so tests/fuzz builds it without the
# core library.
target_include_directories(spectra_fuzz_support
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests ${CMAKE_SOURCE_DIR}/core/include)
target_compile_options(spectra_fuzz_support PRIVATE -Wall -Wextra)
if(NOT SPECTRA_FUZZ)
  return()
endif()

set(SPECTRA_FUZZ_TARGETS)
function(spectra_add_fuzzer name)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE spectra_fuzz_support ${ARGN})
  target_compile_options(${name}_fuzzer PRIVATE -Wall -Wextra)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  add_test(NAME ${name}_fuzzer_corpus
           COMMAND ${name}_fuzzer -runs=0 -rss_limit_mb=2048
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${name}_fuzzer_corpus PROPERTIES LABELS fuzz TIMEOUT 300)
  set(SPECTRA_FUZZ_TARGETS ${SPECTRA_FUZZ_TARGETS} ${name}_fuzzer PARENT_SCOPE)
endfunction()

spectra_add_fuzzer(xml_scene spectra_core)
spectra_add_fuzzer(scene_builder spectra_core)
spectra_add_fuzzer(ply spectra_core)
spectra_add_fuzzer(obj spectra_core)
spectra_add_fuzzer(serialized spectra_core)
spectra_add_fuzzer(png spectra_core)
spectra_add_fuzzer(jpeg spectra_core)
spectra_add_fuzzer(bmp_hdr spectra_core)
spectra_add_fuzzer(exr spectra_core)
if(SPECTRA_BUILD_SERVICE)
  # The `--sweep` text of the command line into the proto, and the server's expansion of it.
  spectra_add_fuzzer(sweep spectra_cli spectra_server)
  # SubmitSweepRequest bytes through RenderServiceImpl::SubmitSweep, in-process.
  spectra_add_fuzzer(submit_sweep spectra_server)
endif()

# `ninja fuzz` builds every target.
add_custom_target(fuzz DEPENDS ${SPECTRA_FUZZ_TARGETS})
