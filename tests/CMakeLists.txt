include(GoogleTest)

# Core tests: GoogleTest, labelled "core" (the ASan/UBSan preset runs exactly these).
add_executable(strutt_core_tests
  core/geometry/test_spur_geometry.cpp
  core/geometry/test_stiffness.cpp
  core/geometry/test_stiffness_four_pairs.cpp
  core/geometry/test_stiffness_published.cpp
  core/scene/test_scene_validate.cpp
  core/scene/test_scene_io.cpp
  core/scene/test_operating_speed.cpp
  core/scene/test_scene_files.cpp
  core/scene/test_scene_override_csv.cpp
  core/scene/test_scene_geometry.cpp
  core/model/test_mesh.cpp
  core/model/test_mesh_long_approach.cpp
  core/model/test_model.cpp
  core/model/test_static.cpp
  core/model/test_static_four_pairs.cpp
  core/model/test_assembly.cpp
  core/floquet/test_floquet_geometry.cpp
  core/floquet/test_floquet_four_pairs.cpp
  core/floquet/test_floquet_hill.cpp
  core/floquet/test_floquet_gear.cpp
  core/floquet/test_invariants.cpp
  core/floquet/test_robustness.cpp
  core/floquet/test_hard_cases_linear.cpp
  core/floquet/test_hard_cases_expm.cpp
  core/floquet/test_hard_cases_marginal.cpp
  core/floquet/test_hard_cases_degenerate.cpp
  core/floquet/test_slow_speeds.cpp
  core/floquet/test_floquet_cell.cpp
  core/floquet/test_small_eigen.cpp
  core/floquet/test_period_family.cpp
  core/stability/test_perturbation.cpp
  core/stability/test_perturbation_numeric.cpp
  core/stability/test_chart.cpp
  core/stability/test_boundary_search.cpp
  core/stability/test_crossing.cpp
  core/stability/test_adaptive_chart.cpp
  core/stability/test_tongue.cpp
  core/response/test_response.cpp
  core/response/test_piecewise_response.cpp
  core/response/test_sweep.cpp
  core/response/test_surface_deviation.cpp
  core/response/test_hard_cases_transient.cpp
  core/response/test_contact_reference.cpp
  core/accuracy/test_work_precision.cpp
  core/accuracy/test_docs_numbers.cpp
  core/study/test_study.cpp
  core/reference/hill_references.cpp)
# core/src: white-box tests of private kernels (floquet/floquet_expm.h, floquet/floquet_internal.h)
target_include_directories(strutt_core_tests PRIVATE core ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(strutt_core_tests PRIVATE strutt::core GTest::gtest_main quadmath
                      strutt_warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # libquadmath's header sits in GCC's private include directory, which clang does not search
  # (the asan preset builds with clang: it compiles the Eigen-heavy code 2-3x faster than GCC).
  # Copy the header alone, so that clang's own intrinsics headers stay first.
  execute_process(COMMAND gcc -print-file-name=include OUTPUT_VARIABLE strutt_gcc_include
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  file(COPY ${strutt_gcc_include}/quadmath.h ${strutt_gcc_include}/quadmath_weak.h
       DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/quadmath)
  target_include_directories(strutt_core_tests SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/quadmath)
endif()
target_compile_definitions(strutt_core_tests PRIVATE
  STRUTT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRUTT_PRESET_DIR="${PROJECT_SOURCE_DIR}/resources/presets")
gtest_discover_tests(strutt_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

if(STRUTT_BUILD_CLI)
  add_subdirectory(cli)
endif()

if(TARGET strutt_ui)
  add_subdirectory(ui)
endif()

if(STRUTT_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  endif()
endif()

# The layer orders of core/README.md and ui/README.md: no include points up (scripts/check-layers).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME core_layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers core)
  set_tests_properties(core_layers PROPERTIES LABELS core)
  add_test(NAME ui_layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-layers ui)
  set_tests_properties(ui_layers PROPERTIES LABELS ui)
  # Every accuracy number quoted in docs/ recomputed (docs/check-docs-numbers.py, ~1 s).
  add_test(NAME docs_numbers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/check-docs-numbers.py
                                     $<TARGET_FILE:strutt_core_tests>)
  set_tests_properties(docs_numbers PROPERTIES LABELS docs)
  # docs/cli.md documents every strutt-cli command and flag of its --help (issue #13).
  if(TARGET strutt-cli)
    add_test(NAME cli_docs COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-cli-docs $<TARGET_FILE:strutt-cli>)
    set_tests_properties(cli_docs PROPERTIES LABELS cli)
  endif()
endif()
