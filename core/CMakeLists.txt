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

add_library(strutt_core
  src/scene.cpp
  src/scene_io.cpp
  src/scene_json_parse.cpp
  src/scene_json.cpp
  src/scene_file.cpp
  src/scene_override.cpp
  src/scene_csv.cpp
  src/number_text.cpp
  src/mesh.cpp
  src/model.cpp
  src/hill.cpp
  src/periodic_system.cpp
  src/floquet.cpp
  src/floquet_methods.cpp
  src/floquet_reference.cpp
  src/linear_periodic.cpp
  src/perturbation.cpp
  src/scene_paths.cpp
  src/executor.cpp
  src/chart.cpp
  src/chart_csv.cpp
  src/work_precision.cpp
  src/tongue.cpp
  src/response.cpp src/static_analysis.cpp
  src/piecewise_response.cpp src/sweep.cpp src/contact_levels.cpp
  src/piecewise_kernels.cpp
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
