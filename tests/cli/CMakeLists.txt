# CLI tests (added with strutt-cli): run the strutt-cli binary against the contract of
# shared/docs/CLI.md. GoogleTest, labelled "cli".
add_executable(strutt_cli_tests test_cli.cpp test_cli_geometry.cpp test_cli_static_response.cpp test_cli_sweep.cpp
               test_cli_study.cpp test_cli_chart_bounds.cpp test_cli_chart_refine.cpp test_cli_plot_png.cpp cli_runner.cpp)
target_link_libraries(strutt_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json
                      strutt_warnings)
target_compile_definitions(strutt_cli_tests PRIVATE STRUTT_CLI="$<TARGET_FILE:strutt-cli>"
                           STRUTT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
add_dependencies(strutt_cli_tests strutt-cli)
gtest_discover_tests(strutt_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

# Studies under MPI: only when strutt-cli was built with MPI (top-level find_package(MPI)).
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli_study_mpi_identity
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_mpi_identity.sh $<TARGET_FILE:strutt-cli> ${MPIEXEC_EXECUTABLE})
  set_tests_properties(cli_study_mpi_identity PROPERTIES LABELS "cli;mpi" TIMEOUT 300)
endif()
