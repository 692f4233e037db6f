# One GoogleTest binary per suite file. A suite is named after the source file it tests
# (scene_builder_test.cpp for core/src/render/scene_builder.cpp) or, when it checks a property across
# files, after that property (bsdf_reciprocity_test, showcase_golden_test).
set(SPECTRA_SLOW_TESTS cbox_regression_test showcase_scenes_test showcase_golden_test peer_image_test
    flat_film_render_test one_pass_sweep_test ptracer_cbox_test sppm_convergence_test)
file(GLOB SPECTRA_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
foreach(_src ${SPECTRA_CORE_TESTS})
  get_filename_component(_name ${_src} NAME_WE)
  # The sanitizer pass of scripts/test runs everything but the slow suites, so it need not
  # compile and link them (minutes of a 2-core CI run).
  if(SPECTRA_SANITIZE AND _name IN_LIST SPECTRA_SLOW_TESTS)
    continue()
  endif()
  add_executable(${_name} ${_src})
  target_include_directories(${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/core/src)
  target_link_libraries(${_name} PRIVATE spectra_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${_name} PRIVATE
    SPECTRA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SPECTRA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes"
    SPECTRA_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
    SPECTRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME ${_name} COMMAND ${_name})
  # Image and statistics suites take minutes under the sanitizers; scripts/test runs them in the
  # Release pass and everything else in both passes.
  if(_name IN_LIST SPECTRA_SLOW_TESTS)
    set_tests_properties(${_name} PROPERTIES LABELS "core;slow" TIMEOUT 900)
  else()
    set_tests_properties(${_name} PROPERTIES LABELS core TIMEOUT 900)
  endif()
endforeach()
# The golden images' SHA-256 (OpenSSL is also the service's digest).
if(TARGET showcase_golden_test)
  find_package(OpenSSL REQUIRED)
  target_link_libraries(showcase_golden_test PRIVATE OpenSSL::Crypto)
endif()

# The render job service: an in-process server on a loopback port per suite.
if(SPECTRA_BUILD_SERVICE)
  file(GLOB SPECTRA_SERVICE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/service/*_test.cpp)
  # The submit client's suites have their own rule below.
  list(FILTER SPECTRA_SERVICE_TESTS EXCLUDE REGEX "/submit_[^/]*_test\\.cpp$")
  foreach(_src ${SPECTRA_SERVICE_TESTS})
    get_filename_component(_name ${_src} NAME_WE)
    add_executable(${_name} ${_src})
    target_include_directories(${_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/service)
    # zlib: hostile_requests.h compresses its zlib bomb.
    target_link_libraries(${_name} PRIVATE spectra_server ZLIB::ZLIB GTest::gtest GTest::gtest_main)
    target_compile_definitions(${_name} PRIVATE
      SPECTRA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      SPECTRA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
    add_test(NAME ${_name} COMMAND ${_name})
    set_tests_properties(${_name} PROPERTIES LABELS service TIMEOUT 300)
  endforeach()
  # The loopback fault test runs the real `spectra serve` (serve_process.h).
  target_compile_definitions(service_fault_test PRIVATE SPECTRA_CLI="$<TARGET_FILE:spectra>")
  add_dependencies(service_fault_test spectra)
endif()

# The command line, run as a user runs it.
if(SPECTRA_BUILD_SERVICE)
  add_executable(cli_test ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.cpp)
  target_link_libraries(cli_test PRIVATE spectra_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(cli_test PRIVATE SPECTRA_CLI="$<TARGET_FILE:spectra>"
                                              SPECTRA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
  add_dependencies(cli_test spectra)
  add_test(NAME cli_test COMMAND cli_test)
  set_tests_properties(cli_test PROPERTIES LABELS cli TIMEOUT 300)

  # `spectra optics` against closed forms and the tmm reference table of tests/core.
  add_executable(optics_cli_test ${CMAKE_CURRENT_SOURCE_DIR}/cli/optics_cli_test.cpp)
  target_include_directories(optics_cli_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(optics_cli_test PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_definitions(optics_cli_test PRIVATE SPECTRA_CLI="$<TARGET_FILE:spectra>")
  add_dependencies(optics_cli_test spectra)
  add_test(NAME optics_cli_test COMMAND optics_cli_test)
  set_tests_properties(optics_cli_test PROPERTIES LABELS cli TIMEOUT 300)
endif()

# The fuzz harness's input helpers (fuzz/): what a fuzzer writes where.
file(GLOB SPECTRA_FUZZ_HELPER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_test.cpp)
foreach(_src ${SPECTRA_FUZZ_HELPER_TESTS})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE spectra_fuzz_support GTest::gtest GTest::gtest_main)
  add_test(NAME ${_name} COMMAND ${_name})
  set_tests_properties(${_name} PROPERTIES LABELS core TIMEOUT 60)
endforeach()

# The `spectra submit` client's parts (contact sheet, manifest, scene assets), in-process.
if(SPECTRA_BUILD_SERVICE)
  file(GLOB SPECTRA_SUBMIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/service/submit_*_test.cpp)
  foreach(_src ${SPECTRA_SUBMIT_TESTS})
    get_filename_component(_name ${_src} NAME_WE)
    add_executable(${_name} ${_src})
    target_link_libraries(${_name} PRIVATE spectra_cli PNG::PNG GTest::gtest GTest::gtest_main)
    target_compile_definitions(${_name} PRIVATE SPECTRA_CLI="$<TARGET_FILE:spectra>"
                                                SPECTRA_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes")
    add_dependencies(${_name} spectra)
    add_test(NAME ${_name} COMMAND ${_name})
    set_tests_properties(${_name} PROPERTIES LABELS service TIMEOUT 600)
  endforeach()
endif()

# `spectra sweep` and the cluster recipes of deploy/, run as a user runs them: the sweep
# commands' layout and bad input; a real single-node Slurm on 127.0.0.1 (exit 77, reported as
# skipped with the reason, where its daemons cannot start); the Kubernetes manifests checked
# offline against the Kubernetes schemas; the Indexed Job's command line with
# $JOB_COMPLETION_INDEX set.
if(SPECTRA_BUILD_SERVICE)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(_deploy_tests ${CMAKE_CURRENT_SOURCE_DIR}/deploy)
  set(_sweep_scene ${_deploy_tests}/sky_sweep.xml)
  add_test(NAME sweep_commands_test
           COMMAND ${Python3_EXECUTABLE} ${_deploy_tests}/sweep_commands_test.py $<TARGET_FILE:spectra> ${_sweep_scene})
  add_test(NAME slurm_sweep_test
           COMMAND bash ${_deploy_tests}/slurm_sweep_test.sh $<TARGET_FILE:spectra> ${CMAKE_SOURCE_DIR}/deploy/slurm
                   ${_sweep_scene})
  add_test(NAME kubernetes_manifests_test
           COMMAND ${Python3_EXECUTABLE} ${_deploy_tests}/kubernetes_manifests_test.py ${CMAKE_SOURCE_DIR}/deploy/kubernetes)
  add_test(NAME kubernetes_index_test
           COMMAND ${Python3_EXECUTABLE} ${_deploy_tests}/kubernetes_index_test.py $<TARGET_FILE:spectra>
                   ${CMAKE_SOURCE_DIR}/deploy/kubernetes ${_sweep_scene})
  add_test(NAME dockerfile_packages_test
           COMMAND ${Python3_EXECUTABLE} ${_deploy_tests}/dockerfile_packages_test.py ${CMAKE_SOURCE_DIR}/scripts/setup
                   ${CMAKE_SOURCE_DIR}/Dockerfile)
  set_tests_properties(sweep_commands_test slurm_sweep_test kubernetes_manifests_test kubernetes_index_test
                       dockerfile_packages_test PROPERTIES LABELS deploy TIMEOUT 240)
  # Its own waits are bounded (250 s at the very worst) below the timeout, so that it stops its
  # daemons itself.
  set_tests_properties(slurm_sweep_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400)
endif()
