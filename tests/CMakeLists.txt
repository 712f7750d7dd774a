include(GoogleTest)

# Core tests: GoogleTest, labelled "core" (the ASan/UBSan preset runs exactly these).
add_executable(strutt_core_tests
  core/test_scene_validate.cpp
  core/test_scene_io.cpp
  core/test_scene_files.cpp
  core/test_scene_override_csv.cpp
  core/test_mesh.cpp
  core/test_model.cpp
  core/test_floquet_hill.cpp
  core/test_floquet_gear.cpp
  core/test_invariants.cpp
  core/test_robustness.cpp
  core/test_hard_cases_linear.cpp
  core/test_hard_cases_expm.cpp
  core/test_hard_cases_marginal.cpp
  core/test_hard_cases_degenerate.cpp
  core/test_hard_cases_transient.cpp
  core/test_perturbation.cpp
  core/test_chart.cpp
  core/test_work_precision.cpp
  core/test_tongue.cpp
  core/test_response.cpp core/test_static.cpp
  core/test_piecewise_response.cpp core/test_sweep.cpp core/test_surface_deviation.cpp
  core/reference/hill_references.cpp)
target_include_directories(strutt_core_tests PRIVATE core)
target_link_libraries(strutt_core_tests PRIVATE strutt::core GTest::gtest_main quadmath
                      strutt_warnings)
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
