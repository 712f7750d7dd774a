# strutt_core: the physics and numerics. Eigen + small header libraries (+ SUNDIALS for the
# reference integrator). No Qt.

# Built-in presets: resources/presets/*.json compiled into the library.
file(GLOB STRUTT_PRESET_FILES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/presets/*.json")
set(STRUTT_PRESETS_CPP "${CMAKE_CURRENT_BINARY_DIR}/presets_data.cpp")
string(REPLACE ";" "," STRUTT_PRESET_LIST "${STRUTT_PRESET_FILES}")
add_custom_command(
  OUTPUT "${STRUTT_PRESETS_CPP}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${STRUTT_PRESETS_CPP} "-DFILES=${STRUTT_PRESET_LIST}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_presets.cmake"
  DEPENDS ${STRUTT_PRESET_FILES} "${CMAKE_CURRENT_SOURCE_DIR}/embed_presets.cmake"
  COMMENT "Embedding scene presets"
  VERBATIM)

# One folder per part; each depends only on the folders listed before it (core/README.md).
add_library(strutt_core
  # geometry: involute spur geometry (ISO 21771), ISO 6336-1 and potential-energy stiffness
  src/geometry/spur.cpp src/geometry/stiffness.cpp
  # scene: the Scene value type, validation, JSON/CSV/override/file I/O, field paths
  src/scene/scene.cpp src/scene/scene_io.cpp src/scene/scene_json_parse.cpp
  src/scene/scene_json.cpp src/scene/scene_file.cpp src/scene/scene_override.cpp
  src/scene/scene_csv.cpp src/scene/scene_paths.cpp src/scene/number_text.cpp
  src/scene/scene_geometry.cpp
  # run: the executor (thread pool) and run control
  src/run/executor.cpp
  # model: mesh waveform, Eq. (13) assembly, static analysis, Hill systems
  src/model/mesh.cpp src/model/model.cpp src/model/hill.cpp src/model/periodic_system.cpp
  src/model/static_analysis.cpp
  # floquet: monodromy methods, general linear periodic systems
  src/floquet/floquet.cpp src/floquet/floquet_methods.cpp src/floquet/floquet_reference.cpp
  src/floquet/linear_periodic.cpp src/floquet/floquet_cell.cpp src/floquet/period_family.cpp
  # stability: charts, boundaries, tongue labels, perturbation theory, chart CSV
  src/stability/tongue.cpp src/stability/perturbation.cpp src/stability/chart.cpp src/stability/adaptive_chart.cpp src/stability/crossing.cpp
  src/stability/boundary_search.cpp
  src/stability/chart_csv.cpp
  # response: transients (piecewise and reference), contact levels, speed sweeps
  src/response/response.cpp src/response/contact_levels.cpp src/response/piecewise_response.cpp
  src/response/piecewise_kernels.cpp src/response/sweep.cpp
  # accuracy: work-precision data of the Floquet methods and the transient integrators
  src/accuracy/work_precision.cpp
  # study: design studies (grids, random samples, design lists) over the analyses above
  src/study/study_spec.cpp src/study/study.cpp
  "${STRUTT_PRESETS_CPP}")
add_library(strutt::core ALIAS strutt_core)
target_include_directories(strutt_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(strutt_core
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
          strutt_warnings)
target_compile_features(strutt_core PUBLIC cxx_std_20)
set_target_properties(strutt_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
